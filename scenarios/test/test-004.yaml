# generated: askhelp scenarios generate --style val --seed 505 (scene 4)
format: askhelp-scenario/1
name: test-004
split: test
scene:
  size: [13.7, 9.5]
  wall_height: 2.6
  wall_thickness: 0.15
  floor_color: '#d2cfc6'
  wall_color: '#a9c3d1'
  ceiling_color: '#e9eef2'
  floor_texture: {kind: tiles, color2: '#9d9b94', scale: 1.0}
  wall_texture: {kind: checker, color2: '#7e929c', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [13.7, 0.0]
  - - [5.38, 2.52]
    - [7.25, 2.52]
  - - [8.08, 2.52]
    - [9.33, 2.52]
  - - [9.33, 2.82]
    - [13.7, 2.82]
  - - [0.0, 3.2]
    - [3.91, 3.2]
  - - [4.82, 3.2]
    - [5.38, 3.2]
  - - [5.38, 5.52]
    - [7.47, 5.52]
  - - [8.38, 5.52]
    - [11.95, 5.52]
  - - [12.93, 5.52]
    - [13.7, 5.52]
  - - [0.0, 5.7]
    - [0.44, 5.7]
  - - [1.43, 5.7]
    - [2.76, 5.7]
  - - [5.38, 6.81]
    - [6.23, 6.81]
  - - [8.03, 6.81]
    - [11.6, 6.81]
  - - [12.53, 6.81]
    - [13.7, 6.81]
  - - [0.0, 6.9]
    - [1.08, 6.9]
  - - [1.94, 6.9]
    - [2.76, 6.9]
  - - [2.76, 6.98]
    - [3.68, 6.98]
  - - [4.52, 6.98]
    - [5.38, 6.98]
  - - [0.0, 9.5]
    - [13.7, 9.5]
  - - [0.0, 0.0]
    - [0.0, 9.5]
  - - [2.76, 3.2]
    - [2.76, 3.66]
  - - [2.76, 4.6]
    - [2.76, 9.5]
  - - [2.85, 0.0]
    - [2.85, 0.66]
  - - [2.85, 2.27]
    - [2.85, 3.2]
  - - [5.38, 0.0]
    - [5.38, 0.94]
  - - [5.38, 1.85]
    - [5.38, 9.5]
  - - [8.39, 6.81]
    - [8.39, 8.15]
  - - [8.39, 9.01]
    - [8.39, 9.5]
  - - [9.33, 0.0]
    - [9.33, 1.24]
  - - [9.33, 2.11]
    - [9.33, 5.52]
  - - [9.56, 6.81]
    - [9.56, 7.95]
  - - [9.56, 8.76]
    - [9.56, 9.5]
  - - [13.7, 0.0]
    - [13.7, 9.5]
  obstacles:
  - shape: cylinder
    center: [8.83, 6.12]
    radius: 0.22
    height: 0.96
    color: '#27ae60'
  - shape: cylinder
    center: [10.66, 6.34]
    radius: 0.17
    height: 0.41
    color: '#27ae60'
  - shape: box
    center: [13.3, 3.52]
    size: [0.98, 0.58, 1.02]
    yaw_deg: 88.2
    color: '#16a085'
  - shape: box
    center: [13.43, 0.78]
    size: [1.18, 0.33, 1.49]
    yaw_deg: 92.1
    color: '#8e44ad'
  - shape: box
    center: [11.17, 0.86]
    size: [1.99, 1.52, 0.53]
    yaw_deg: -2.4
    color: '#27ae60'
  - shape: box
    center: [5.65, 3.56]
    size: [1.62, 0.33, 1.6]
    yaw_deg: 89.7
    color: '#ecf0f1'
  - shape: box
    center: [7.27, 3.57]
    size: [0.49, 0.52, 0.92]
    yaw_deg: 131.9
    color: '#ecf0f1'
  - shape: cylinder
    center: [8.88, 4.93]
    radius: 0.16
    height: 0.75
    color: '#f1c40f'
  - shape: box
    center: [6.5, 5.18]
    size: [1.02, 0.46, 1.12]
    yaw_deg: 0.9
    color: '#c0392b'
  - shape: box
    center: [8.36, 3.91]
    size: [0.51, 0.54, 0.95]
    yaw_deg: 9.2
    color: '#27ae60'
  - shape: box
    center: [7.65, 0.58]
    size: [2.11, 0.95, 0.82]
    yaw_deg: 2.1
    color: '#8e44ad'
  - shape: cylinder
    center: [5.03, 8.02]
    radius: 0.23
    height: 1.23
    color: '#2e4a62'
  - shape: cylinder
    center: [4.46, 8.9]
    radius: 0.19
    height: 0.52
    color: '#8e44ad'
  - shape: box
    center: [3.47, 6.04]
    size: [0.53, 0.51, 0.86]
    yaw_deg: 137.7
    color: '#34495e'
  - shape: cylinder
    center: [0.52, 7.88]
    radius: 0.29
    height: 0.82
    color: '#f1c40f'
  - shape: box
    center: [2.14, 9.2]
    size: [0.86, 0.39, 1.29]
    yaw_deg: 1.5
    color: '#2e4a62'
  - shape: cylinder
    center: [1.08, 4.6]
    radius: 0.16
    height: 0.94
    color: '#c0392b'
  - shape: box
    center: [0.76, 3.49]
    size: [0.85, 0.36, 1.89]
    yaw_deg: 2.6
    color: '#34495e'
  - shape: box
    center: [1.74, 2.32]
    size: [0.51, 0.46, 0.9]
    yaw_deg: 37.9
    color: '#2e4a62'
  - shape: cylinder
    center: [0.28, 0.85]
    radius: 0.17
    height: 0.47
    color: '#ecf0f1'
  - shape: cylinder
    center: [1.45, 0.35]
    radius: 0.2
    height: 0.69
    color: '#c0392b'
episodes:
- id: test-004/000
  start: [11.73, 2.02]
  start_heading_deg: 86.4
  goal: [10.62, 7.98]
- id: test-004/001
  start: [6.08, 4.17]
  start_heading_deg: -7.7
  goal: [13.03, 8.08]
- id: test-004/002
  start: [0.38, 2.53]
  start_heading_deg: 176.7
  goal: [4.38, 4.33]
- id: test-004/003
  start: [12.48, 5.48]
  start_heading_deg: -166.4
  goal: [3.88, 6.48]
- id: test-004/004
  start: [1.62, 7.08]
  start_heading_deg: -109.6
  goal: [7.12, 5.83]
- id: test-004/005
  start: [11.23, 5.88]
  start_heading_deg: -100.3
  goal: [8.38, 1.98]
- id: test-004/006
  start: [10.83, 7.83]
  start_heading_deg: 22.3
  goal: [6.03, 2.02]
- id: test-004/007
  start: [2.23, 5.33]
  start_heading_deg: 148.2
  goal: [3.18, 8.28]
- id: test-004/008
  start: [6.83, 5.88]
  start_heading_deg: 32.8
  goal: [4.98, 4.28]
- id: test-004/009
  start: [4.08, 5.28]
  start_heading_deg: -73.0
  goal: [9.03, 2.02]
- id: test-004/010
  start: [4.98, 5.93]
  start_heading_deg: -124.2
  goal: [10.73, 9.08]
- id: test-004/011
  start: [9.93, 7.12]
  start_heading_deg: -98.6
  goal: [5.83, 0.38]
- id: test-004/012
  start: [0.93, 5.12]
  start_heading_deg: 116.5
  goal: [7.58, 4.42]
- id: test-004/013
  start: [12.78, 1.28]
  start_heading_deg: -142.1
  goal: [6.98, 6.43]
- id: test-004/014
  start: [13.08, 2.02]
  start_heading_deg: -87.1
  goal: [5.73, 4.88]
- id: test-004/015
  start: [10.58, 4.98]
  start_heading_deg: 17.9
  goal: [7.73, 8.33]
- id: test-004/016
  start: [6.58, 8.58]
  start_heading_deg: -104.7
  goal: [12.43, 1.93]
- id: test-004/017
  start: [10.62, 8.83]
  start_heading_deg: 97.0
  goal: [2.78, 1.48]
- id: test-004/018
  start: [12.88, 2.33]
  start_heading_deg: 74.1
  goal: [7.88, 8.72]
- id: test-004/019
  start: [2.98, 1.78]
  start_heading_deg: 160.5
  goal: [1.62, 5.03]
