# generated: askhelp scenarios generate --style val --seed 505 (scene 0)
format: askhelp-scenario/1
name: test-000
split: test
scene:
  size: [15.8, 9.0]
  wall_height: 2.6
  wall_thickness: 0.15
  floor_color: '#d2cfc6'
  wall_color: '#b5aec6'
  ceiling_color: '#e9eef2'
  floor_texture: {kind: tiles, color2: '#9d9b94', scale: 1.0}
  walls:
  - - [0.0, 0.0]
    - [15.8, 0.0]
  - - [12.23, 2.47]
    - [13.23, 2.47]
  - - [14.1, 2.47]
    - [15.8, 2.47]
  - - [9.38, 2.49]
    - [12.23, 2.49]
  - - [0.0, 2.57]
    - [5.65, 2.57]
  - - [0.0, 5.04]
    - [0.35, 5.04]
  - - [1.15, 5.04]
    - [3.73, 5.04]
  - - [4.71, 5.04]
    - [5.65, 5.04]
  - - [5.65, 5.14]
    - [12.23, 5.14]
  - - [12.23, 5.36]
    - [13.02, 5.36]
  - - [13.95, 5.36]
    - [15.8, 5.36]
  - - [0.0, 6.43]
    - [1.73, 6.43]
  - - [2.58, 6.43]
    - [3.95, 6.43]
  - - [4.78, 6.43]
    - [5.65, 6.43]
  - - [0.0, 9.0]
    - [15.8, 9.0]
  - - [0.0, 0.0]
    - [0.0, 9.0]
  - - [2.41, 2.57]
    - [2.41, 5.04]
  - - [2.9, 0.0]
    - [2.9, 0.77]
  - - [2.9, 1.61]
    - [2.9, 2.57]
  - - [3.17, 6.43]
    - [3.17, 9.0]
  - - [5.65, 0.0]
    - [5.65, 0.53]
  - - [5.65, 1.35]
    - [5.65, 3.15]
  - - [5.65, 3.96]
    - [5.65, 7.48]
  - - [5.65, 8.34]
    - [5.65, 9.0]
  - - [8.12, 0.0]
    - [8.12, 1.4]
  - - [8.12, 2.37]
    - [8.12, 5.14]
  - - [8.24, 5.14]
    - [8.24, 6.46]
  - - [8.24, 7.39]
    - [8.24, 9.0]
  - - [9.36, 5.14]
    - [9.36, 5.45]
  - - [9.36, 6.37]
    - [9.36, 9.0]
  - - [9.38, 0.0]
    - [9.38, 0.94]
  - - [9.38, 1.9]
    - [9.38, 3.42]
  - - [9.38, 4.31]
    - [9.38, 5.14]
  - - [12.23, 0.0]
    - [12.23, 0.94]
  - - [12.23, 1.75]
    - [12.23, 9.0]
  - - [15.8, 0.0]
    - [15.8, 9.0]
  obstacles:
  - shape: cylinder
    center: [13.54, 7.88]
    radius: 0.23
    height: 0.47
    color: '#16a085'
  - shape: box
    center: [15.23, 4.26]
    size: [1.84, 0.93, 0.79]
    yaw_deg: 92.0
    color: '#8e44ad'
  - shape: cylinder
    center: [12.72, 3.35]
    radius: 0.18
    height: 0.57
    color: '#f1c40f'
  - shape: cylinder
    center: [13.02, 4.27]
    radius: 0.24
    height: 0.56
    color: '#8e44ad'
  - shape: box
    center: [14.02, 0.32]
    size: [1.24, 0.43, 1.23]
    yaw_deg: 1.4
    color: '#c0392b'
  - shape: cylinder
    center: [14.75, 1.45]
    radius: 0.23
    height: 0.71
    color: '#34495e'
  - shape: box
    center: [11.88, 5.99]
    size: [0.83, 0.49, 1.1]
    yaw_deg: 87.3
    color: '#2e4a62'
  - shape: box
    center: [10.52, 7.67]
    size: [0.49, 0.54, 1.0]
    yaw_deg: 172.6
    color: '#2e4a62'
  - shape: box
    center: [7.44, 8.64]
    size: [0.93, 0.5, 0.92]
    yaw_deg: 1.3
    color: '#27ae60'
  - shape: box
    center: [7.59, 5.9]
    size: [0.46, 0.55, 1.0]
    yaw_deg: 46.2
    color: '#27ae60'
  - shape: box
    center: [11.32, 4.37]
    size: [0.5, 0.53, 0.86]
    yaw_deg: 10.7
    color: '#8e44ad'
  - shape: box
    center: [9.97, 0.34]
    size: [0.73, 0.48, 1.25]
    yaw_deg: 1.8
    color: '#8e44ad'
  - shape: cylinder
    center: [11.35, 0.85]
    radius: 0.19
    height: 0.73
    color: '#2e4a62'
  - shape: box
    center: [7.01, 0.39]
    size: [0.86, 0.56, 1.34]
    yaw_deg: -1.4
    color: '#f1c40f'
  - shape: cylinder
    center: [6.56, 4.09]
    radius: 0.19
    height: 0.43
    color: '#8e44ad'
  - shape: cylinder
    center: [3.11, 5.93]
    radius: 0.21
    height: 0.7
    color: '#27ae60'
  - shape: box
    center: [2.53, 8.14]
    size: [0.5, 0.49, 0.88]
    yaw_deg: 68.0
    color: '#34495e'
  - shape: box
    center: [1.44, 3.56]
    size: [0.52, 0.46, 0.99]
    yaw_deg: 87.9
    color: '#8e44ad'
  - shape: box
    center: [4.71, 1.93]
    size: [0.45, 0.52, 0.98]
    yaw_deg: 3.6
    color: '#16a085'
  - shape: box
    center: [0.79, 1.47]
    size: [1.99, 1.37, 0.54]
    yaw_deg: 90.3
    color: '#34495e'
episodes:
- id: test-000/000
  start: [2.02, 3.08]
  start_heading_deg: -82.2
  goal: [3.62, 4.67]
- id: test-000/001
  start: [6.62, 7.88]
  start_heading_deg: 77.9
  goal: [11.23, 6.62]
- id: test-000/002
  start: [11.38, 5.62]
  start_heading_deg: 37.7
  goal: [9.83, 2.18]
- id: test-000/003
  start: [1.23, 7.03]
  start_heading_deg: -52.4
  goal: [9.98, 5.78]
- id: test-000/004
  start: [9.03, 0.43]
  start_heading_deg: -175.0
  goal: [8.62, 6.83]
- id: test-000/005
  start: [13.53, 4.12]
  start_heading_deg: 177.1
  goal: [1.62, 6.03]
- id: test-000/006
  start: [11.38, 3.33]
  start_heading_deg: 149.4
  goal: [6.98, 3.33]
- id: test-000/007
  start: [11.83, 7.73]
  start_heading_deg: 8.8
  goal: [9.73, 4.83]
- id: test-000/008
  start: [2.43, 7.48]
  start_heading_deg: -119.9
  goal: [13.18, 4.98]
- id: test-000/009
  start: [5.33, 2.98]
  start_heading_deg: -10.3
  goal: [11.48, 3.33]
- id: test-000/010
  start: [12.78, 2.88]
  start_heading_deg: 88.9
  goal: [8.62, 3.93]
- id: test-000/011
  start: [14.88, 7.83]
  start_heading_deg: 59.6
  goal: [6.58, 4.78]
- id: test-000/012
  start: [8.83, 4.28]
  start_heading_deg: -164.4
  goal: [15.48, 2.78]
- id: test-000/013
  start: [1.33, 5.68]
  start_heading_deg: -170.6
  goal: [9.33, 3.98]
- id: test-000/014
  start: [1.83, 0.68]
  start_heading_deg: -143.5
  goal: [15.12, 7.48]
- id: test-000/015
  start: [1.38, 2.88]
  start_heading_deg: 139.8
  goal: [4.73, 0.43]
- id: test-000/016
  start: [14.88, 0.33]
  start_heading_deg: -96.6
  goal: [4.67, 7.38]
- id: test-000/017
  start: [14.68, 1.98]
  start_heading_deg: -70.9
  goal: [5.12, 6.03]
- id: test-000/018
  start: [7.62, 2.62]
  start_heading_deg: -124.0
  goal: [14.62, 6.48]
- id: test-000/019
  start: [8.83, 7.93]
  start_heading_deg: -55.0
  goal: [1.43, 5.58]
