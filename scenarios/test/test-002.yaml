# generated: askhelp scenarios generate --style val --seed 505 (scene 2)
format: askhelp-scenario/1
name: test-002
split: test
scene:
  size: [14.3, 12.4]
  wall_height: 2.6
  wall_thickness: 0.15
  floor_color: '#b0b7a4'
  wall_color: '#9fb0bd'
  ceiling_color: '#fafafa'
  floor_texture: {kind: checker, color2: '#84897b', scale: 1.0}
  wall_texture: {kind: checker, color2: '#77848d', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [14.3, 0.0]
  - - [6.15, 2.43]
    - [7.44, 2.43]
  - - [8.4, 2.43]
    - [8.95, 2.43]
  - - [8.95, 2.6]
    - [10.14, 2.6]
  - - [10.95, 2.6]
    - [11.73, 2.6]
  - - [0.0, 3.26]
    - [0.89, 3.26]
  - - [1.76, 3.26]
    - [4.69, 3.26]
  - - [5.51, 3.26]
    - [6.15, 3.26]
  - - [0.0, 4.66]
    - [1.17, 4.66]
  - - [2.03, 4.66]
    - [3.82, 4.66]
  - - [4.64, 4.66]
    - [6.15, 4.66]
  - - [6.15, 5.03]
    - [6.95, 5.03]
  - - [7.95, 5.03]
    - [12.75, 5.03]
  - - [13.67, 5.03]
    - [14.3, 5.03]
  - - [0.0, 7.59]
    - [1.11, 7.59]
  - - [2.02, 7.59]
    - [4.18, 7.59]
  - - [5.12, 7.59]
    - [6.15, 7.59]
  - - [6.15, 8.09]
    - [6.6, 8.09]
  - - [7.53, 8.09]
    - [10.04, 8.09]
  - - [11.02, 8.09]
    - [12.34, 8.09]
  - - [13.29, 8.09]
    - [14.3, 8.09]
  - - [0.0, 8.91]
    - [2.2, 8.91]
  - - [3.02, 8.91]
    - [4.87, 8.91]
  - - [5.74, 8.91]
    - [6.15, 8.91]
  - - [6.15, 9.2]
    - [7.95, 9.2]
  - - [8.92, 9.2]
    - [10.19, 9.2]
  - - [11.17, 9.2]
    - [14.3, 9.2]
  - - [0.0, 12.4]
    - [14.3, 12.4]
  - - [0.0, 0.0]
    - [0.0, 12.4]
  - - [2.41, 0.0]
    - [2.41, 0.55]
  - - [2.41, 1.41]
    - [2.41, 3.26]
  - - [2.75, 4.66]
    - [2.75, 7.59]
  - - [3.47, 8.91]
    - [3.47, 12.4]
  - - [3.56, 0.0]
    - [3.56, 1.08]
  - - [3.56, 1.98]
    - [3.56, 3.26]
  - - [6.15, 0.0]
    - [6.15, 3.56]
  - - [6.15, 4.36]
    - [6.15, 5.83]
  - - [6.15, 6.67]
    - [6.15, 12.4]
  - - [8.89, 5.03]
    - [8.89, 8.09]
  - - [8.95, 0.0]
    - [8.95, 1.2]
  - - [8.95, 2.11]
    - [8.95, 5.03]
  - - [9.54, 9.2]
    - [9.54, 12.4]
  - - [11.49, 5.03]
    - [11.49, 8.09]
  - - [11.73, 0.0]
    - [11.73, 1.34]
  - - [11.73, 2.24]
    - [11.73, 5.03]
  - - [14.3, 0.0]
    - [14.3, 12.4]
  obstacles:
  - shape: box
    center: [13.61, 11.26]
    size: [2.04, 1.18, 0.61]
    yaw_deg: 92.3
    color: '#27ae60'
  - shape: box
    center: [12.78, 9.48]
    size: [1.17, 0.35, 1.82]
    yaw_deg: 0.6
    color: '#c0392b'
  - shape: cylinder
    center: [7.23, 9.9]
    radius: 0.2
    height: 0.61
    color: '#34495e'
  - shape: box
    center: [9.17, 11.02]
    size: [0.78, 0.54, 1.26]
    yaw_deg: 91.2
    color: '#ecf0f1'
  - shape: box
    center: [7.21, 12.01]
    size: [1.12, 0.58, 1.29]
    yaw_deg: 2.8
    color: '#c0392b'
  - shape: box
    center: [10.95, 6.33]
    size: [1.65, 0.87, 0.77]
    yaw_deg: 87.9
    color: '#8e44ad'
  - shape: box
    center: [9.54, 6.88]
    size: [0.54, 0.55, 0.98]
    yaw_deg: 69.2
    color: '#16a085'
  - shape: cylinder
    center: [7.4, 6.05]
    radius: 0.22
    height: 0.55
    color: '#2e4a62'
  - shape: box
    center: [14.03, 1.94]
    size: [1.79, 0.33, 1.63]
    yaw_deg: 89.4
    color: '#ecf0f1'
  - shape: cylinder
    center: [9.3, 4.2]
    radius: 0.18
    height: 0.68
    color: '#c0392b'
  - shape: box
    center: [10.55, 4.12]
    size: [0.51, 0.55, 0.94]
    yaw_deg: 32.1
    color: '#2e4a62'
  - shape: box
    center: [10.35, 0.77]
    size: [0.55, 0.52, 0.92]
    yaw_deg: 34.6
    color: '#c0392b'
  - shape: cylinder
    center: [8.25, 3.47]
    radius: 0.24
    height: 1.09
    color: '#2e4a62'
  - shape: cylinder
    center: [0.33, 8.22]
    radius: 0.2
    height: 0.53
    color: '#16a085'
  - shape: box
    center: [4.0, 10.83]
    size: [1.84, 0.84, 0.86]
    yaw_deg: 88.1
    color: '#c0392b'
  - shape: cylinder
    center: [5.69, 10.76]
    radius: 0.17
    height: 0.56
    color: '#8e44ad'
  - shape: box
    center: [5.6, 11.81]
    size: [0.51, 0.51, 0.94]
    yaw_deg: 157.1
    color: '#ecf0f1'
  - shape: box
    center: [1.77, 11.03]
    size: [0.54, 0.52, 0.86]
    yaw_deg: 164.1
    color: '#16a085'
  - shape: cylinder
    center: [0.44, 10.47]
    radius: 0.25
    height: 0.64
    color: '#8e44ad'
  - shape: box
    center: [0.61, 12.06]
    size: [0.78, 0.46, 1.31]
    yaw_deg: 2.9
    color: '#27ae60'
  - shape: cylinder
    center: [1.6, 9.79]
    radius: 0.17
    height: 0.58
    color: '#f1c40f'
  - shape: cylinder
    center: [4.63, 6.58]
    radius: 0.21
    height: 0.63
    color: '#8e44ad'
  - shape: box
    center: [0.28, 5.87]
    size: [1.66, 0.35, 1.28]
    yaw_deg: 88.9
    color: '#ecf0f1'
  - shape: cylinder
    center: [3.18, 2.65]
    radius: 0.22
    height: 0.53
    color: '#2e4a62'
episodes:
- id: test-002/000
  start: [2.93, 11.18]
  start_heading_deg: 39.8
  goal: [10.03, 3.53]
- id: test-002/001
  start: [13.43, 1.78]
  start_heading_deg: 147.6
  goal: [9.33, 4.62]
- id: test-002/002
  start: [2.78, 10.58]
  start_heading_deg: -138.8
  goal: [7.98, 5.58]
- id: test-002/003
  start: [7.43, 4.93]
  start_heading_deg: 121.3
  goal: [4.88, 5.43]
- id: test-002/004
  start: [2.08, 9.98]
  start_heading_deg: -153.2
  goal: [7.38, 0.68]
- id: test-002/005
  start: [12.28, 4.12]
  start_heading_deg: 143.2
  goal: [9.58, 5.78]
- id: test-002/006
  start: [3.08, 10.53]
  start_heading_deg: -46.9
  goal: [6.83, 7.28]
- id: test-002/007
  start: [0.58, 11.43]
  start_heading_deg: 60.7
  goal: [11.03, 9.83]
- id: test-002/008
  start: [4.48, 5.03]
  start_heading_deg: 160.3
  goal: [7.88, 9.58]
- id: test-002/009
  start: [12.33, 10.93]
  start_heading_deg: 40.2
  goal: [7.03, 2.93]
- id: test-002/010
  start: [0.38, 3.73]
  start_heading_deg: -66.2
  goal: [12.93, 6.43]
- id: test-002/011
  start: [3.88, 5.83]
  start_heading_deg: 149.2
  goal: [2.88, 9.78]
- id: test-002/012
  start: [9.47, 1.03]
  start_heading_deg: -49.0
  goal: [12.53, 4.28]
- id: test-002/013
  start: [13.68, 3.53]
  start_heading_deg: -48.6
  goal: [0.98, 2.78]
- id: test-002/014
  start: [4.67, 7.62]
  start_heading_deg: 119.0
  goal: [7.23, 10.78]
- id: test-002/015
  start: [1.23, 6.38]
  start_heading_deg: -67.8
  goal: [4.62, 8.28]
- id: test-002/016
  start: [12.62, 10.33]
  start_heading_deg: -178.1
  goal: [8.38, 9.73]
- id: test-002/017
  start: [12.28, 1.43]
  start_heading_deg: 23.5
  goal: [8.53, 6.12]
- id: test-002/018
  start: [8.03, 9.53]
  start_heading_deg: 171.9
  goal: [10.33, 2.18]
- id: test-002/019
  start: [12.62, 4.62]
  start_heading_deg: -107.7
  goal: [1.88, 6.88]
