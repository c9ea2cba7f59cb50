# generated: askhelp scenarios generate --style val --seed 505 (scene 7)
format: askhelp-scenario/1
name: test-007
split: test
scene:
  size: [14.5, 9.0]
  wall_height: 2.6
  wall_thickness: 0.15
  floor_color: '#c9c9c9'
  wall_color: '#c4ccd6'
  ceiling_color: '#e9eef2'
  floor_texture: {kind: checker, color2: '#969696', scale: 1.0}
  walls:
  - - [0.0, 0.0]
    - [14.5, 0.0]
  - - [9.62, 2.91]
    - [12.72, 2.91]
  - - [13.66, 2.91]
    - [14.5, 2.91]
  - - [0.0, 3.34]
    - [4.35, 3.34]
  - - [5.68, 4.13]
    - [6.9, 4.13]
  - - [7.78, 4.13]
    - [8.46, 4.13]
  - - [5.68, 5.33]
    - [6.71, 5.33]
  - - [7.56, 5.33]
    - [8.46, 5.33]
  - - [9.62, 5.36]
    - [9.95, 5.36]
  - - [10.92, 5.36]
    - [12.4, 5.36]
  - - [13.29, 5.36]
    - [14.5, 5.36]
  - - [0.0, 6.27]
    - [4.35, 6.27]
  - - [9.62, 6.59]
    - [12.41, 6.59]
  - - [13.4, 6.59]
    - [14.5, 6.59]
  - - [0.0, 9.0]
    - [14.5, 9.0]
  - - [0.0, 0.0]
    - [0.0, 9.0]
  - - [4.35, 0.0]
    - [4.35, 1.15]
  - - [4.35, 1.99]
    - [4.35, 4.55]
  - - [4.35, 5.5]
    - [4.35, 7.0]
  - - [4.35, 7.92]
    - [4.35, 9.0]
  - - [5.68, 0.0]
    - [5.68, 1.02]
  - - [5.68, 1.99]
    - [5.68, 6.63]
  - - [5.68, 7.54]
    - [5.68, 9.0]
  - - [8.46, 0.0]
    - [8.46, 0.72]
  - - [8.46, 1.64]
    - [8.46, 6.65]
  - - [8.46, 7.57]
    - [8.46, 9.0]
  - - [9.62, 0.0]
    - [9.62, 1.58]
  - - [9.62, 2.46]
    - [9.62, 3.71]
  - - [9.62, 4.61]
    - [9.62, 7.36]
  - - [9.62, 8.17]
    - [9.62, 9.0]
  - - [12.03, 2.91]
    - [12.03, 5.36]
  - - [12.05, 6.59]
    - [12.05, 9.0]
  - - [12.09, 0.0]
    - [12.09, 2.91]
  - - [14.5, 0.0]
    - [14.5, 9.0]
  obstacles:
  - shape: box
    center: [10.52, 8.73]
    size: [1.18, 0.32, 1.24]
    yaw_deg: 2.2
    color: '#ecf0f1'
  - shape: box
    center: [10.82, 7.12]
    size: [0.53, 0.52, 0.89]
    yaw_deg: 134.7
    color: '#f1c40f'
  - shape: cylinder
    center: [13.48, 4.25]
    radius: 0.26
    height: 0.89
    color: '#c0392b'
  - shape: box
    center: [10.97, 3.3]
    size: [0.67, 0.57, 1.19]
    yaw_deg: -1.4
    color: '#34495e'
  - shape: box
    center: [11.83, 0.84]
    size: [1.44, 0.31, 1.39]
    yaw_deg: 92.3
    color: '#8e44ad'
  - shape: box
    center: [1.72, 8.67]
    size: [0.94, 0.44, 1.63]
    yaw_deg: -2.9
    color: '#ecf0f1'
  - shape: box
    center: [0.4, 7.16]
    size: [0.72, 0.6, 1.32]
    yaw_deg: 87.2
    color: '#27ae60'
  - shape: box
    center: [0.38, 8.44]
    size: [0.65, 0.55, 0.95]
    yaw_deg: 88.6
    color: '#c0392b'
  - shape: box
    center: [2.43, 4.04]
    size: [2.09, 1.2, 0.57]
    yaw_deg: 0.8
    color: '#8e44ad'
  - shape: box
    center: [0.62, 1.76]
    size: [2.07, 1.04, 0.63]
    yaw_deg: 87.1
    color: '#8e44ad'
  - shape: cylinder
    center: [2.09, 1.9]
    radius: 0.29
    height: 0.76
    color: '#34495e'
  - shape: cylinder
    center: [3.77, 2.5]
    radius: 0.25
    height: 0.5
    color: '#16a085'
episodes:
- id: test-007/000
  start: [6.68, 6.18]
  start_heading_deg: -171.6
  goal: [9.03, 2.53]
- id: test-007/001
  start: [11.58, 7.18]
  start_heading_deg: 22.4
  goal: [7.62, 4.48]
- id: test-007/002
  start: [12.53, 0.83]
  start_heading_deg: -39.1
  goal: [3.43, 4.93]
- id: test-007/003
  start: [8.97, 0.73]
  start_heading_deg: 20.7
  goal: [12.93, 1.48]
- id: test-007/004
  start: [13.18, 8.62]
  start_heading_deg: 90.7
  goal: [11.48, 7.43]
- id: test-007/005
  start: [12.88, 7.88]
  start_heading_deg: -21.8
  goal: [3.58, 7.73]
- id: test-007/006
  start: [2.43, 5.93]
  start_heading_deg: -50.6
  goal: [1.73, 1.03]
- id: test-007/007
  start: [10.18, 7.53]
  start_heading_deg: -135.9
  goal: [7.58, 3.08]
- id: test-007/008
  start: [5.33, 5.78]
  start_heading_deg: -102.8
  goal: [7.88, 1.28]
- id: test-007/009
  start: [13.08, 0.33]
  start_heading_deg: -14.8
  goal: [14.08, 5.78]
- id: test-007/010
  start: [7.93, 6.33]
  start_heading_deg: 154.7
  goal: [13.93, 2.02]
- id: test-007/011
  start: [6.68, 8.53]
  start_heading_deg: 77.6
  goal: [12.88, 4.17]
- id: test-007/012
  start: [2.08, 6.68]
  start_heading_deg: 137.1
  goal: [10.68, 2.08]
- id: test-007/013
  start: [12.48, 4.62]
  start_heading_deg: -67.9
  goal: [1.23, 5.23]
- id: test-007/014
  start: [8.78, 0.48]
  start_heading_deg: -42.0
  goal: [10.78, 2.12]
- id: test-007/015
  start: [2.48, 2.38]
  start_heading_deg: -53.3
  goal: [9.03, 5.03]
- id: test-007/016
  start: [9.12, 2.73]
  start_heading_deg: 96.6
  goal: [11.53, 8.47]
- id: test-007/017
  start: [4.78, 6.28]
  start_heading_deg: 127.5
  goal: [1.33, 5.23]
- id: test-007/018
  start: [12.48, 6.18]
  start_heading_deg: 73.2
  goal: [6.38, 1.62]
- id: test-007/019
  start: [3.78, 1.83]
  start_heading_deg: -75.9
  goal: [14.03, 1.12]
