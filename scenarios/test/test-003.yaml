# generated: askhelp scenarios generate --style val --seed 505 (scene 3)
format: askhelp-scenario/1
name: test-003
split: test
scene:
  size: [15.6, 12.4]
  wall_height: 2.6
  wall_thickness: 0.15
  floor_color: '#d2cfc6'
  wall_color: '#9fb0bd'
  ceiling_color: '#e9eef2'
  floor_texture: {kind: tiles, color2: '#9d9b94', scale: 1.0}
  wall_texture: {kind: checker, color2: '#77848d', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [15.6, 0.0]
  - - [13.12, 2.66]
    - [14.08, 2.66]
  - - [14.91, 2.66]
    - [15.6, 2.66]
  - - [5.24, 2.75]
    - [6.67, 2.75]
  - - [7.67, 2.75]
    - [9.09, 2.75]
  - - [0.0, 3.16]
    - [0.7, 3.16]
  - - [1.64, 3.16]
    - [2.56, 3.16]
  - - [2.56, 3.31]
    - [3.2, 3.31]
  - - [4.13, 3.31]
    - [5.24, 3.31]
  - - [9.09, 3.39]
    - [9.39, 3.39]
  - - [10.36, 3.39]
    - [13.12, 3.39]
  - - [13.12, 3.95]
    - [13.49, 3.95]
  - - [14.44, 3.95]
    - [15.6, 3.95]
  - - [0.0, 5.9]
    - [1.25, 5.9]
  - - [2.16, 5.9]
    - [3.13, 5.9]
  - - [4.04, 5.9]
    - [5.24, 5.9]
  - - [5.24, 6.43]
    - [6.5, 6.43]
  - - [7.37, 6.43]
    - [11.15, 6.43]
  - - [12.01, 6.43]
    - [13.94, 6.43]
  - - [14.81, 6.43]
    - [15.6, 6.43]
  - - [5.24, 7.74]
    - [6.47, 7.74]
  - - [7.28, 7.74]
    - [10.42, 7.74]
  - - [11.41, 7.74]
    - [13.7, 7.74]
  - - [14.56, 7.74]
    - [15.6, 7.74]
  - - [0.0, 8.47]
    - [0.64, 8.47]
  - - [1.49, 8.47]
    - [3.88, 8.47]
  - - [4.82, 8.47]
    - [5.24, 8.47]
  - - [0.0, 9.83]
    - [0.87, 9.83]
  - - [1.73, 9.83]
    - [3.28, 9.83]
  - - [4.18, 9.83]
    - [5.24, 9.83]
  - - [0.0, 12.4]
    - [15.6, 12.4]
  - - [0.0, 0.0]
    - [0.0, 12.4]
  - - [2.56, 0.0]
    - [2.56, 5.9]
  - - [2.56, 9.83]
    - [2.56, 12.4]
  - - [2.69, 5.9]
    - [2.69, 6.43]
  - - [2.69, 7.33]
    - [2.69, 8.47]
  - - [5.24, 0.0]
    - [5.24, 3.62]
  - - [5.24, 5.59]
    - [5.24, 11.1]
  - - [5.24, 11.98]
    - [5.24, 12.4]
  - - [8.25, 7.74]
    - [8.25, 10.73]
  - - [8.25, 11.69]
    - [8.25, 12.4]
  - - [9.09, 0.0]
    - [9.09, 4.39]
  - - [9.09, 5.21]
    - [9.09, 6.43]
  - - [9.44, 7.74]
    - [9.44, 11.11]
  - - [9.44, 12.02]
    - [9.44, 12.4]
  - - [12.43, 7.74]
    - [12.43, 12.4]
  - - [13.12, 0.0]
    - [13.12, 6.43]
  - - [15.6, 0.0]
    - [15.6, 12.4]
  obstacles:
  - shape: box
    center: [14.47, 9.89]
    size: [1.59, 0.73, 0.75]
    yaw_deg: 132.1
    color: '#16a085'
  - shape: cylinder
    center: [8.58, 9.01]
    radius: 0.22
    height: 0.9
    color: '#8e44ad'
  - shape: box
    center: [11.97, 8.25]
    size: [0.45, 0.48, 0.95]
    yaw_deg: 55.5
    color: '#2e4a62'
  - shape: box
    center: [5.56, 8.8]
    size: [1.5, 0.42, 1.48]
    yaw_deg: 91.7
    color: '#34495e'
  - shape: cylinder
    center: [6.7, 9.04]
    radius: 0.15
    height: 0.62
    color: '#f1c40f'
  - shape: cylinder
    center: [6.66, 10.33]
    radius: 0.15
    height: 0.51
    color: '#ecf0f1'
  - shape: box
    center: [6.63, 12.11]
    size: [1.21, 0.38, 1.94]
    yaw_deg: 2.8
    color: '#ecf0f1'
  - shape: cylinder
    center: [15.02, 3.66]
    radius: 0.17
    height: 0.51
    color: '#2e4a62'
  - shape: box
    center: [13.52, 5.25]
    size: [0.76, 0.59, 1.2]
    yaw_deg: 88.8
    color: '#8e44ad'
  - shape: cylinder
    center: [10.49, 4.24]
    radius: 0.19
    height: 0.6
    color: '#f1c40f'
  - shape: cylinder
    center: [11.96, 4.7]
    radius: 0.17
    height: 0.58
    color: '#2e4a62'
  - shape: box
    center: [11.72, 3.68]
    size: [0.81, 0.37, 1.74]
    yaw_deg: -1.7
    color: '#2e4a62'
  - shape: box
    center: [10.3, 5.44]
    size: [0.49, 0.53, 1.0]
    yaw_deg: 29.2
    color: '#c0392b'
  - shape: box
    center: [12.83, 1.14]
    size: [0.85, 0.37, 1.63]
    yaw_deg: 89.8
    color: '#34495e'
  - shape: box
    center: [7.38, 0.88]
    size: [1.94, 1.54, 0.59]
    yaw_deg: -2.9
    color: '#16a085'
  - shape: cylinder
    center: [5.69, 2.05]
    radius: 0.18
    height: 0.42
    color: '#34495e'
  - shape: box
    center: [2.92, 10.96]
    size: [0.85, 0.52, 0.98]
    yaw_deg: 91.6
    color: '#2e4a62'
  - shape: box
    center: [4.17, 11.44]
    size: [0.51, 0.48, 0.93]
    yaw_deg: 86.5
    color: '#ecf0f1'
  - shape: cylinder
    center: [1.67, 11.26]
    radius: 0.22
    height: 1.2
    color: '#f1c40f'
  - shape: box
    center: [1.56, 4.73]
    size: [1.36, 0.62, 0.75]
    yaw_deg: 175.7
    color: '#c0392b'
  - shape: box
    center: [1.39, 0.57]
    size: [1.91, 0.93, 0.88]
    yaw_deg: 0.7
    color: '#c0392b'
episodes:
- id: test-003/000
  start: [10.48, 8.47]
  start_heading_deg: -169.1
  goal: [1.78, 2.18]
- id: test-003/001
  start: [8.78, 4.48]
  start_heading_deg: -28.6
  goal: [3.48, 7.28]
- id: test-003/002
  start: [1.83, 7.43]
  start_heading_deg: 90.9
  goal: [14.23, 11.43]
- id: test-003/003
  start: [3.08, 1.53]
  start_heading_deg: -98.2
  goal: [13.18, 9.83]
- id: test-003/004
  start: [10.73, 6.93]
  start_heading_deg: 36.2
  goal: [8.38, 4.98]
- id: test-003/005
  start: [0.58, 2.58]
  start_heading_deg: -163.3
  goal: [10.98, 7.98]
- id: test-003/006
  start: [4.38, 1.62]
  start_heading_deg: 92.9
  goal: [13.83, 8.12]
- id: test-003/007
  start: [13.48, 4.62]
  start_heading_deg: 112.4
  goal: [9.58, 4.78]
- id: test-003/008
  start: [3.58, 11.08]
  start_heading_deg: -74.2
  goal: [7.23, 5.03]
- id: test-003/009
  start: [4.42, 2.93]
  start_heading_deg: -10.5
  goal: [6.12, 0.88]
- id: test-003/010
  start: [0.33, 3.68]
  start_heading_deg: 9.1
  goal: [3.78, 1.68]
- id: test-003/011
  start: [10.18, 3.88]
  start_heading_deg: -174.3
  goal: [1.68, 9.12]
- id: test-003/012
  start: [8.72, 11.33]
  start_heading_deg: -100.3
  goal: [11.68, 1.18]
- id: test-003/013
  start: [10.93, 5.33]
  start_heading_deg: -126.8
  goal: [13.98, 9.03]
- id: test-003/014
  start: [8.38, 11.38]
  start_heading_deg: -78.0
  goal: [11.93, 2.27]
- id: test-003/015
  start: [12.78, 4.62]
  start_heading_deg: -126.8
  goal: [15.03, 8.93]
- id: test-003/016
  start: [3.93, 7.33]
  start_heading_deg: -16.3
  goal: [14.93, 7.08]
- id: test-003/017
  start: [12.62, 2.08]
  start_heading_deg: -92.0
  goal: [7.53, 9.22]
- id: test-003/018
  start: [8.62, 5.12]
  start_heading_deg: 99.9
  goal: [0.83, 4.12]
- id: test-003/019
  start: [5.18, 4.42]
  start_heading_deg: 146.2
  goal: [13.62, 1.78]
