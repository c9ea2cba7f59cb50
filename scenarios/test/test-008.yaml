# generated: askhelp scenarios generate --style val --seed 505 (scene 8)
format: askhelp-scenario/1
name: test-008
split: test
scene:
  size: [13.4, 12.0]
  wall_height: 2.6
  wall_thickness: 0.15
  floor_color: '#b0b7a4'
  wall_color: '#b5aec6'
  ceiling_color: '#fafafa'
  floor_texture: {kind: tiles, color2: '#84897b', scale: 1.0}
  wall_texture: {kind: checker, color2: '#878294', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [13.4, 0.0]
  - - [0.0, 2.84]
    - [1.79, 2.84]
  - - [2.75, 2.84]
    - [4.43, 2.84]
  - - [4.43, 4.17]
    - [5.15, 4.17]
  - - [6.06, 4.17]
    - [7.64, 4.17]
  - - [7.64, 4.24]
    - [8.58, 4.24]
  - - [9.53, 4.24]
    - [11.46, 4.24]
  - - [12.45, 4.24]
    - [13.4, 4.24]
  - - [0.0, 6.09]
    - [2.36, 6.09]
  - - [3.26, 6.09]
    - [4.43, 6.09]
  - - [7.64, 8.46]
    - [8.12, 8.46]
  - - [8.98, 8.46]
    - [11.91, 8.46]
  - - [12.88, 8.46]
    - [13.4, 8.46]
  - - [0.0, 8.72]
    - [0.62, 8.72]
  - - [1.54, 8.72]
    - [7.64, 8.72]
  - - [0.0, 12.0]
    - [13.4, 12.0]
  - - [0.0, 0.0]
    - [0.0, 12.0]
  - - [4.43, 0.0]
    - [4.43, 1.13]
  - - [4.43, 1.97]
    - [4.43, 4.85]
  - - [4.43, 5.74]
    - [4.43, 8.72]
  - - [4.74, 8.72]
    - [4.74, 12.0]
  - - [7.64, 0.0]
    - [7.64, 2.72]
  - - [7.64, 3.61]
    - [7.64, 9.33]
  - - [7.64, 10.21]
    - [7.64, 12.0]
  - - [10.05, 4.24]
    - [10.05, 8.46]
  - - [10.59, 0.0]
    - [10.59, 1.22]
  - - [10.59, 2.16]
    - [10.59, 4.24]
  - - [10.9, 8.46]
    - [10.9, 12.0]
  - - [13.4, 0.0]
    - [13.4, 12.0]
  obstacles:
  - shape: box
    center: [12.86, 10.38]
    size: [1.65, 0.86, 0.75]
    yaw_deg: 88.6
    color: '#ecf0f1'
  - shape: box
    center: [11.41, 10.62]
    size: [0.51, 0.5, 0.85]
    yaw_deg: 84.9
    color: '#27ae60'
  - shape: box
    center: [10.63, 5.76]
    size: [1.98, 0.94, 0.89]
    yaw_deg: 92.4
    color: '#8e44ad'
  - shape: cylinder
    center: [12.32, 6.43]
    radius: 0.22
    height: 1.24
    color: '#f1c40f'
  - shape: box
    center: [13.14, 5.05]
    size: [1.32, 0.31, 1.92]
    yaw_deg: 92.3
    color: '#c0392b'
  - shape: cylinder
    center: [11.31, 7.48]
    radius: 0.22
    height: 0.41
    color: '#ecf0f1'
  - shape: box
    center: [8.39, 6.62]
    size: [1.99, 1.3, 0.57]
    yaw_deg: 89.9
    color: '#2e4a62'
  - shape: cylinder
    center: [12.8, 0.51]
    radius: 0.26
    height: 1.12
    color: '#8e44ad'
  - shape: cylinder
    center: [12.17, 2.54]
    radius: 0.22
    height: 0.77
    color: '#f1c40f'
  - shape: box
    center: [11.7, 1.08]
    size: [0.5, 0.49, 0.9]
    yaw_deg: 127.6
    color: '#2e4a62'
  - shape: cylinder
    center: [10.98, 3.06]
    radius: 0.28
    height: 0.94
    color: '#34495e'
  - shape: box
    center: [13.14, 3.02]
    size: [0.9, 0.3, 1.84]
    yaw_deg: 92.8
    color: '#f1c40f'
  - shape: box
    center: [8.58, 1.7]
    size: [0.92, 0.68, 0.75]
    yaw_deg: 98.8
    color: '#16a085'
  - shape: box
    center: [8.45, 0.39]
    size: [1.04, 0.58, 0.96]
    yaw_deg: -0.9
    color: '#ecf0f1'
  - shape: cylinder
    center: [9.73, 2.41]
    radius: 0.23
    height: 0.65
    color: '#2e4a62'
  - shape: cylinder
    center: [5.5, 11.43]
    radius: 0.17
    height: 0.57
    color: '#27ae60'
  - shape: box
    center: [4.0, 10.33]
    size: [2.0, 1.26, 0.62]
    yaw_deg: 88.3
    color: '#27ae60'
  - shape: box
    center: [6.08, 8.18]
    size: [1.72, 0.87, 0.76]
    yaw_deg: 0.9
    color: '#27ae60'
  - shape: box
    center: [5.77, 6.25]
    size: [0.45, 0.5, 0.91]
    yaw_deg: 76.4
    color: '#8e44ad'
  - shape: cylinder
    center: [5.16, 2.44]
    radius: 0.28
    height: 1.03
    color: '#27ae60'
  - shape: box
    center: [5.78, 1.28]
    size: [0.5, 0.47, 0.86]
    yaw_deg: 169.3
    color: '#2e4a62'
  - shape: box
    center: [7.14, 2.01]
    size: [0.53, 0.52, 0.87]
    yaw_deg: 13.6
    color: '#2e4a62'
  - shape: cylinder
    center: [4.03, 7.94]
    radius: 0.2
    height: 0.57
    color: '#34495e'
  - shape: box
    center: [2.51, 7.46]
    size: [1.47, 0.91, 0.75]
    yaw_deg: 21.2
    color: '#f1c40f'
  - shape: box
    center: [1.4, 4.7]
    size: [1.4, 0.92, 0.78]
    yaw_deg: 133.7
    color: '#f1c40f'
  - shape: cylinder
    center: [3.71, 3.43]
    radius: 0.28
    height: 1.08
    color: '#c0392b'
  - shape: cylinder
    center: [3.18, 1.46]
    radius: 0.2
    height: 0.59
    color: '#34495e'
  - shape: box
    center: [1.96, 0.35]
    size: [0.68, 0.49, 1.31]
    yaw_deg: -1.1
    color: '#c0392b'
episodes:
- id: test-008/000
  start: [9.33, 4.98]
  start_heading_deg: 165.7
  goal: [11.03, 8.08]
- id: test-008/001
  start: [8.68, 5.12]
  start_heading_deg: -118.2
  goal: [6.78, 4.83]
- id: test-008/002
  start: [5.58, 9.28]
  start_heading_deg: 103.7
  goal: [9.18, 2.12]
- id: test-008/003
  start: [9.73, 1.78]
  start_heading_deg: -171.0
  goal: [7.08, 7.18]
- id: test-008/004
  start: [10.23, 3.73]
  start_heading_deg: -16.7
  goal: [10.03, 9.93]
- id: test-008/005
  start: [2.43, 5.53]
  start_heading_deg: -140.9
  goal: [2.08, 11.08]
- id: test-008/006
  start: [9.68, 6.78]
  start_heading_deg: 69.7
  goal: [5.78, 3.08]
- id: test-008/007
  start: [12.03, 3.78]
  start_heading_deg: 32.0
  goal: [7.58, 3.23]
- id: test-008/008
  start: [12.98, 7.08]
  start_heading_deg: 82.2
  goal: [0.73, 4.12]
- id: test-008/009
  start: [0.58, 5.38]
  start_heading_deg: -82.8
  goal: [10.38, 8.03]
- id: test-008/010
  start: [9.38, 9.43]
  start_heading_deg: -95.1
  goal: [11.03, 2.02]
- id: test-008/011
  start: [1.43, 7.03]
  start_heading_deg: 110.2
  goal: [0.98, 0.78]
- id: test-008/012
  start: [2.48, 9.22]
  start_heading_deg: -34.7
  goal: [6.28, 9.12]
- id: test-008/013
  start: [4.03, 1.03]
  start_heading_deg: 32.0
  goal: [1.58, 10.73]
- id: test-008/014
  start: [11.88, 8.83]
  start_heading_deg: 54.0
  goal: [2.83, 3.58]
- id: test-008/015
  start: [4.78, 5.93]
  start_heading_deg: -164.4
  goal: [5.43, 9.78]
- id: test-008/016
  start: [2.58, 4.88]
  start_heading_deg: -155.3
  goal: [9.18, 4.08]
- id: test-008/017
  start: [1.88, 9.22]
  start_heading_deg: -17.5
  goal: [11.48, 2.33]
- id: test-008/018
  start: [12.03, 9.18]
  start_heading_deg: 29.3
  goal: [8.78, 4.73]
- id: test-008/019
  start: [11.83, 3.73]
  start_heading_deg: 42.1
  goal: [3.33, 5.62]
