# generated: askhelp scenarios generate --style val --seed 505 (scene 5)
format: askhelp-scenario/1
name: test-005
split: test
scene:
  size: [16.0, 12.3]
  wall_height: 2.6
  wall_thickness: 0.15
  floor_color: '#7f8c8d'
  wall_color: '#c4ccd6'
  ceiling_color: '#fafafa'
  floor_texture: {kind: tiles, color2: '#5f6969', scale: 1.0}
  wall_texture: {kind: stripes, color2: '#9399a0', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [16.0, 0.0]
  - - [0.0, 2.71]
    - [1.16, 2.71]
  - - [2.09, 2.71]
    - [3.79, 2.71]
  - - [3.79, 3.98]
    - [5.19, 3.98]
  - - [6.06, 3.98]
    - [7.38, 3.98]
  - - [8.21, 3.98]
    - [11.23, 3.98]
  - - [13.19, 3.98]
    - [14.67, 3.98]
  - - [15.67, 3.98]
    - [16.0, 3.98]
  - - [0.0, 5.18]
    - [3.79, 5.18]
  - - [3.79, 5.22]
    - [10.82, 5.22]
  - - [11.73, 5.22]
    - [14.12, 5.22]
  - - [15.1, 5.22]
    - [16.0, 5.22]
  - - [13.35, 8.43]
    - [13.86, 8.43]
  - - [14.77, 8.43]
    - [16.0, 8.43]
  - - [9.25, 8.52]
    - [11.43, 8.52]
  - - [12.36, 8.52]
    - [13.35, 8.52]
  - - [3.79, 8.78]
    - [7.96, 8.78]
  - - [0.0, 9.31]
    - [1.02, 9.31]
  - - [1.9, 9.31]
    - [3.79, 9.31]
  - - [13.35, 9.54]
    - [14.21, 9.54]
  - - [15.04, 9.54]
    - [16.0, 9.54]
  - - [9.25, 9.84]
    - [10.3, 9.84]
  - - [11.27, 9.84]
    - [13.35, 9.84]
  - - [0.0, 12.3]
    - [16.0, 12.3]
  - - [0.0, 0.0]
    - [0.0, 12.3]
  - - [3.79, 0.0]
    - [3.79, 1.16]
  - - [3.79, 2.05]
    - [3.79, 6.26]
  - - [3.79, 7.09]
    - [3.79, 12.3]
  - - [6.99, 0.0]
    - [6.99, 3.98]
  - - [7.96, 5.22]
    - [7.96, 6.17]
  - - [7.96, 7.14]
    - [7.96, 9.5]
  - - [7.96, 10.36]
    - [7.96, 12.3]
  - - [9.25, 5.22]
    - [9.25, 10.16]
  - - [9.25, 10.98]
    - [9.25, 12.3]
  - - [9.55, 0.0]
    - [9.55, 0.97]
  - - [9.55, 1.91]
    - [9.55, 3.98]
  - - [10.86, 0.0]
    - [10.86, 1.66]
  - - [10.86, 2.46]
    - [10.86, 3.98]
  - - [13.35, 5.22]
    - [13.35, 12.3]
  - - [13.54, 0.0]
    - [13.54, 3.98]
  - - [16.0, 0.0]
    - [16.0, 12.3]
  obstacles:
  - shape: cylinder
    center: [8.48, 8.91]
    radius: 0.19
    height: 0.56
    color: '#c0392b'
  - shape: cylinder
    center: [10.53, 11.38]
    radius: 0.23
    height: 0.97
    color: '#c0392b'
  - shape: box
    center: [12.02, 10.96]
    size: [1.47, 0.95, 0.72]
    yaw_deg: 161.3
    color: '#ecf0f1'
  - shape: cylinder
    center: [10.49, 7.52]
    radius: 0.27
    height: 0.6
    color: '#c0392b'
  - shape: box
    center: [4.34, 10.22]
    size: [1.71, 0.9, 0.86]
    yaw_deg: 91.1
    color: '#27ae60'
  - shape: box
    center: [6.53, 8.08]
    size: [0.92, 0.73, 0.77]
    yaw_deg: 2.0
    color: '#16a085'
  - shape: box
    center: [6.87, 5.62]
    size: [0.74, 0.59, 1.06]
    yaw_deg: 2.2
    color: '#c0392b'
  - shape: cylinder
    center: [5.83, 6.78]
    radius: 0.24
    height: 0.59
    color: '#f1c40f'
  - shape: cylinder
    center: [5.07, 7.73]
    radius: 0.18
    height: 1.09
    color: '#16a085'
  - shape: box
    center: [14.67, 1.43]
    size: [1.34, 0.6, 0.74]
    yaw_deg: 95.1
    color: '#ecf0f1'
  - shape: box
    center: [13.01, 1.67]
    size: [1.75, 0.84, 0.82]
    yaw_deg: 87.4
    color: '#f1c40f'
  - shape: cylinder
    center: [8.6, 2.98]
    radius: 0.15
    height: 0.45
    color: '#c0392b'
  - shape: box
    center: [7.38, 1.87]
    size: [0.67, 0.56, 1.04]
    yaw_deg: 92.2
    color: '#f1c40f'
  - shape: box
    center: [8.7, 0.29]
    size: [1.22, 0.37, 2.0]
    yaw_deg: -0.5
    color: '#27ae60'
  - shape: cylinder
    center: [1.2, 11.5]
    radius: 0.21
    height: 0.65
    color: '#ecf0f1'
  - shape: box
    center: [0.27, 7.3]
    size: [1.72, 0.33, 1.62]
    yaw_deg: 89.7
    color: '#16a085'
  - shape: box
    center: [1.73, 5.8]
    size: [0.54, 0.5, 0.9]
    yaw_deg: 19.8
    color: '#c0392b'
  - shape: cylinder
    center: [0.44, 1.19]
    radius: 0.26
    height: 0.7
    color: '#c0392b'
  - shape: box
    center: [2.23, 1.02]
    size: [0.45, 0.52, 0.96]
    yaw_deg: 134.7
    color: '#27ae60'
episodes:
- id: test-005/000
  start: [11.48, 2.83]
  start_heading_deg: -146.2
  goal: [8.38, 11.23]
- id: test-005/001
  start: [0.93, 4.53]
  start_heading_deg: -25.3
  goal: [5.08, 3.12]
- id: test-005/002
  start: [4.17, 6.43]
  start_heading_deg: -10.7
  goal: [14.38, 6.58]
- id: test-005/003
  start: [0.68, 11.08]
  start_heading_deg: 77.5
  goal: [6.53, 10.23]
- id: test-005/004
  start: [4.98, 0.68]
  start_heading_deg: 24.9
  goal: [15.38, 1.93]
- id: test-005/005
  start: [9.73, 8.97]
  start_heading_deg: 130.3
  goal: [12.58, 3.68]
- id: test-005/006
  start: [14.23, 4.48]
  start_heading_deg: -132.1
  goal: [12.93, 8.97]
- id: test-005/007
  start: [6.28, 11.12]
  start_heading_deg: -35.8
  goal: [2.48, 7.53]
- id: test-005/008
  start: [11.68, 6.28]
  start_heading_deg: 175.2
  goal: [15.33, 10.98]
- id: test-005/009
  start: [3.48, 2.02]
  start_heading_deg: -163.7
  goal: [15.48, 10.73]
- id: test-005/010
  start: [10.68, 4.73]
  start_heading_deg: 179.6
  goal: [5.08, 6.98]
- id: test-005/011
  start: [13.93, 10.62]
  start_heading_deg: 131.1
  goal: [2.08, 2.38]
- id: test-005/012
  start: [5.38, 9.53]
  start_heading_deg: -123.0
  goal: [3.12, 5.73]
- id: test-005/013
  start: [14.62, 10.38]
  start_heading_deg: -150.7
  goal: [12.43, 7.33]
- id: test-005/014
  start: [6.23, 10.98]
  start_heading_deg: -179.9
  goal: [1.12, 5.83]
- id: test-005/015
  start: [14.62, 11.83]
  start_heading_deg: 30.5
  goal: [12.58, 5.83]
- id: test-005/016
  start: [9.03, 4.33]
  start_heading_deg: 91.7
  goal: [14.33, 11.62]
- id: test-005/017
  start: [11.18, 0.62]
  start_heading_deg: -97.8
  goal: [6.18, 5.83]
- id: test-005/018
  start: [4.93, 6.98]
  start_heading_deg: 171.4
  goal: [9.83, 8.08]
- id: test-005/019
  start: [6.38, 11.73]
  start_heading_deg: 12.8
  goal: [11.68, 8.97]
