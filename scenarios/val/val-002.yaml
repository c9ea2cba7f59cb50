# generated: askhelp scenarios generate --style val --seed 202 (scene 2)
format: askhelp-scenario/1
name: val-002
split: val
scene:
  size: [15.3, 12.3]
  wall_height: 2.6
  wall_thickness: 0.15
  floor_color: '#b0b7a4'
  wall_color: '#b7cbbf'
  ceiling_color: '#fafafa'
  floor_texture: {kind: tiles, color2: '#84897b', scale: 1.0}
  wall_texture: {kind: tiles, color2: '#89988f', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [15.3, 0.0]
  - - [0.0, 2.43]
    - [1.1, 2.43]
  - - [1.91, 2.43]
    - [3.14, 2.43]
  - - [4.43, 3.12]
    - [5.42, 3.12]
  - - [6.25, 3.12]
    - [9.49, 3.12]
  - - [10.49, 3.12]
    - [12.89, 3.12]
  - - [13.79, 3.12]
    - [15.3, 3.12]
  - - [0.0, 3.65]
    - [1.43, 3.65]
  - - [2.41, 3.65]
    - [3.14, 3.65]
  - - [4.43, 4.41]
    - [6.25, 4.41]
  - - [7.15, 4.41]
    - [9.15, 4.41]
  - - [10.13, 4.41]
    - [13.46, 4.41]
  - - [14.33, 4.41]
    - [15.3, 4.41]
  - - [0.0, 6.25]
    - [0.97, 6.25]
  - - [1.84, 6.25]
    - [3.14, 6.25]
  - - [4.43, 6.82]
    - [7.83, 6.82]
  - - [7.83, 7.29]
    - [8.75, 7.29]
  - - [9.61, 7.29]
    - [11.59, 7.29]
  - - [0.0, 7.35]
    - [0.61, 7.35]
  - - [2.3, 7.35]
    - [3.14, 7.35]
  - - [12.71, 7.8]
    - [13.3, 7.8]
  - - [14.19, 7.8]
    - [15.3, 7.8]
  - - [7.83, 8.56]
    - [8.53, 8.56]
  - - [9.51, 8.56]
    - [11.59, 8.56]
  - - [12.71, 9.05]
    - [13.61, 9.05]
  - - [14.41, 9.05]
    - [15.3, 9.05]
  - - [4.43, 9.29]
    - [7.83, 9.29]
  - - [0.0, 9.82]
    - [3.14, 9.82]
  - - [0.0, 12.3]
    - [15.3, 12.3]
  - - [0.0, 0.0]
    - [0.0, 12.3]
  - - [3.14, 0.0]
    - [3.14, 1.16]
  - - [3.14, 2.09]
    - [3.14, 4.22]
  - - [3.14, 5.12]
    - [3.14, 10.99]
  - - [3.14, 11.89]
    - [3.14, 12.3]
  - - [4.43, 0.0]
    - [4.43, 0.33]
  - - [4.43, 2.78]
    - [4.43, 4.73]
  - - [4.43, 6.36]
    - [4.43, 7.42]
  - - [4.43, 8.3]
    - [4.43, 10.41]
  - - [4.43, 11.31]
    - [4.43, 12.3]
  - - [7.18, 0.0]
    - [7.18, 0.91]
  - - [7.18, 1.85]
    - [7.18, 3.12]
  - - [7.83, 4.41]
    - [7.83, 12.3]
  - - [8.51, 0.0]
    - [8.51, 3.12]
  - - [11.52, 0.0]
    - [11.52, 0.95]
  - - [11.52, 1.93]
    - [11.52, 3.12]
  - - [11.59, 4.41]
    - [11.59, 5.07]
  - - [11.59, 6.02]
    - [11.59, 9.69]
  - - [11.59, 10.67]
    - [11.59, 12.3]
  - - [12.71, 4.41]
    - [12.71, 12.3]
  - - [15.3, 0.0]
    - [15.3, 12.3]
  obstacles:
  - shape: cylinder
    center: [3.48, 8.47]
    radius: 0.2
    height: 0.93
    color: '#2e4a62'
  - shape: cylinder
    center: [12.04, 7.21]
    radius: 0.17
    height: 0.59
    color: '#2e4a62'
  - shape: cylinder
    center: [11.89, 8.92]
    radius: 0.16
    height: 0.54
    color: '#ecf0f1'
  - shape: box
    center: [14.17, 11.51]
    size: [2.04, 1.37, 0.52]
    yaw_deg: -1.8
    color: '#2e4a62'
  - shape: cylinder
    center: [14.97, 9.61]
    radius: 0.22
    height: 0.82
    color: '#16a085'
  - shape: box
    center: [14.95, 5.16]
    size: [1.0, 0.49, 1.22]
    yaw_deg: 89.1
    color: '#c0392b'
  - shape: cylinder
    center: [11.24, 8.2]
    radius: 0.22
    height: 0.7
    color: '#16a085'
  - shape: box
    center: [8.58, 9.61]
    size: [0.47, 0.45, 0.94]
    yaw_deg: 135.0
    color: '#ecf0f1'
  - shape: box
    center: [8.45, 11.94]
    size: [0.97, 0.51, 1.11]
    yaw_deg: -0.6
    color: '#34495e'
  - shape: box
    center: [9.31, 10.33]
    size: [0.54, 0.46, 1.0]
    yaw_deg: 139.8
    color: '#34495e'
  - shape: box
    center: [8.19, 5.6]
    size: [0.83, 0.51, 1.22]
    yaw_deg: 89.3
    color: '#16a085'
  - shape: cylinder
    center: [9.95, 5.46]
    radius: 0.18
    height: 0.47
    color: '#34495e'
  - shape: cylinder
    center: [10.72, 6.27]
    radius: 0.21
    height: 0.68
    color: '#f1c40f'
  - shape: box
    center: [6.35, 8.54]
    size: [0.47, 0.54, 0.9]
    yaw_deg: 60.3
    color: '#2e4a62'
  - shape: cylinder
    center: [7.51, 7.81]
    radius: 0.2
    height: 0.48
    color: '#34495e'
  - shape: cylinder
    center: [5.58, 5.07]
    radius: 0.22
    height: 0.62
    color: '#2e4a62'
  - shape: box
    center: [6.3, 6.43]
    size: [1.06, 0.57, 1.21]
    yaw_deg: -0.3
    color: '#ecf0f1'
  - shape: cylinder
    center: [14.87, 1.81]
    radius: 0.17
    height: 0.4
    color: '#ecf0f1'
  - shape: cylinder
    center: [12.97, 2.0]
    radius: 0.18
    height: 0.67
    color: '#f1c40f'
  - shape: box
    center: [9.34, 0.34]
    size: [0.85, 0.46, 1.21]
    yaw_deg: 0.7
    color: '#c0392b'
  - shape: cylinder
    center: [6.17, 1.06]
    radius: 0.17
    height: 0.55
    color: '#ecf0f1'
  - shape: cylinder
    center: [0.68, 10.59]
    radius: 0.24
    height: 0.68
    color: '#ecf0f1'
  - shape: box
    center: [2.48, 10.08]
    size: [0.88, 0.31, 1.55]
    yaw_deg: 0.8
    color: '#8e44ad'
  - shape: cylinder
    center: [1.09, 8.53]
    radius: 0.21
    height: 0.64
    color: '#c0392b'
  - shape: box
    center: [0.4, 5.37]
    size: [0.72, 0.59, 0.92]
    yaw_deg: 92.7
    color: '#34495e'
  - shape: box
    center: [1.85, 4.7]
    size: [0.48, 0.49, 0.95]
    yaw_deg: 6.9
    color: '#f1c40f'
  - shape: box
    center: [1.06, 0.54]
    size: [1.76, 0.87, 0.79]
    yaw_deg: 1.4
    color: '#c0392b'
episodes:
- id: val-002/000
  start: [9.93, 3.23]
  start_heading_deg: -119.1
  goal: [4.03, 0.98]
- id: val-002/001
  start: [7.78, 1.23]
  start_heading_deg: -105.5
  goal: [6.28, 3.48]
- id: val-002/002
  start: [10.12, 11.03]
  start_heading_deg: -42.2
  goal: [5.43, 8.88]
- id: val-002/003
  start: [6.73, 5.48]
  start_heading_deg: 109.9
  goal: [2.02, 2.08]
- id: val-002/004
  start: [5.48, 8.47]
  start_heading_deg: 5.0
  goal: [3.48, 9.28]
- id: val-002/005
  start: [9.43, 8.03]
  start_heading_deg: -30.1
  goal: [1.53, 8.38]
- id: val-002/006
  start: [10.78, 9.47]
  start_heading_deg: -102.9
  goal: [10.53, 1.93]
- id: val-002/007
  start: [11.18, 11.78]
  start_heading_deg: -65.4
  goal: [14.33, 2.08]
- id: val-002/008
  start: [9.12, 5.23]
  start_heading_deg: 87.5
  goal: [2.27, 5.08]
- id: val-002/009
  start: [0.98, 4.28]
  start_heading_deg: -21.1
  goal: [4.08, 8.62]
- id: val-002/010
  start: [10.28, 3.62]
  start_heading_deg: 45.5
  goal: [7.12, 11.98]
- id: val-002/011
  start: [8.62, 11.43]
  start_heading_deg: 123.2
  goal: [3.48, 2.38]
- id: val-002/012
  start: [11.12, 6.93]
  start_heading_deg: -69.2
  goal: [10.18, 7.73]
- id: val-002/013
  start: [7.18, 11.38]
  start_heading_deg: -29.6
  goal: [9.22, 7.08]
- id: val-002/014
  start: [2.62, 3.28]
  start_heading_deg: 16.3
  goal: [11.12, 10.12]
- id: val-002/015
  start: [5.28, 11.98]
  start_heading_deg: 61.7
  goal: [13.98, 6.03]
- id: val-002/016
  start: [1.68, 10.62]
  start_heading_deg: -24.0
  goal: [10.43, 10.38]
- id: val-002/017
  start: [10.28, 6.33]
  start_heading_deg: -9.9
  goal: [13.18, 8.28]
- id: val-002/018
  start: [2.83, 8.12]
  start_heading_deg: 4.9
  goal: [4.62, 7.88]
- id: val-002/019
  start: [10.98, 5.12]
  start_heading_deg: -27.9
  goal: [0.38, 4.73]
