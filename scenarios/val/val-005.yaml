# generated: askhelp scenarios generate --style val --seed 202 (scene 5)
format: askhelp-scenario/1
name: val-005
split: val
scene:
  size: [14.6, 9.3]
  wall_height: 2.6
  wall_thickness: 0.15
  floor_color: '#c9c9c9'
  wall_color: '#9fb0bd'
  ceiling_color: '#fafafa'
  floor_texture: {kind: tiles, color2: '#969696', scale: 1.0}
  wall_texture: {kind: stripes, color2: '#77848d', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [14.6, 0.0]
  - - [5.49, 3.0]
    - [6.32, 3.0]
  - - [7.3, 3.0]
    - [9.41, 3.0]
  - - [10.36, 3.0]
    - [12.04, 3.0]
  - - [12.04, 3.86]
    - [12.49, 3.86]
  - - [13.41, 3.86]
    - [14.6, 3.86]
  - - [0.0, 4.6]
    - [1.36, 4.6]
  - - [2.36, 4.6]
    - [3.33, 4.6]
  - - [4.2, 4.6]
    - [5.49, 4.6]
  - - [0.0, 5.98]
    - [0.54, 5.98]
  - - [1.48, 5.98]
    - [3.1, 5.98]
  - - [4.01, 5.98]
    - [5.49, 5.98]
  - - [5.49, 6.61]
    - [10.88, 6.61]
  - - [11.7, 6.61]
    - [12.88, 6.61]
  - - [13.87, 6.61]
    - [14.6, 6.61]
  - - [0.0, 9.3]
    - [14.6, 9.3]
  - - [0.0, 0.0]
    - [0.0, 9.3]
  - - [2.65, 5.98]
    - [2.65, 7.86]
  - - [2.65, 8.82]
    - [2.65, 9.3]
  - - [2.97, 0.0]
    - [2.97, 4.6]
  - - [5.49, 0.0]
    - [5.49, 3.3]
  - - [5.49, 4.3]
    - [5.49, 7.7]
  - - [5.49, 8.56]
    - [5.49, 9.3]
  - - [8.0, 0.0]
    - [8.0, 3.0]
  - - [8.36, 6.61]
    - [8.36, 7.55]
  - - [8.36, 8.48]
    - [8.36, 9.3]
  - - [8.5, 3.0]
    - [8.5, 6.61]
  - - [12.04, 0.0]
    - [12.04, 0.56]
  - - [12.04, 1.49]
    - [12.04, 6.61]
  - - [12.16, 6.61]
    - [12.16, 9.3]
  - - [14.6, 0.0]
    - [14.6, 9.3]
  obstacles:
  - shape: box
    center: [12.46, 7.97]
    size: [1.6, 0.38, 1.33]
    yaw_deg: 87.8
    color: '#c0392b'
  - shape: cylinder
    center: [14.01, 8.5]
    radius: 0.16
    height: 0.67
    color: '#16a085'
  - shape: cylinder
    center: [10.85, 8.35]
    radius: 0.21
    height: 0.56
    color: '#8e44ad'
  - shape: cylinder
    center: [10.21, 7.33]
    radius: 0.19
    height: 1.28
    color: '#ecf0f1'
  - shape: cylinder
    center: [12.44, 2.87]
    radius: 0.24
    height: 0.89
    color: '#ecf0f1'
  - shape: cylinder
    center: [9.44, 6.12]
    radius: 0.23
    height: 0.62
    color: '#c0392b'
  - shape: box
    center: [11.68, 4.67]
    size: [1.08, 0.51, 1.0]
    yaw_deg: 89.7
    color: '#f1c40f'
  - shape: box
    center: [9.12, 4.51]
    size: [0.53, 0.46, 0.97]
    yaw_deg: 21.7
    color: '#2e4a62'
  - shape: box
    center: [7.52, 4.64]
    size: [0.81, 0.98, 0.74]
    yaw_deg: 61.6
    color: '#ecf0f1'
  - shape: cylinder
    center: [9.41, 0.72]
    radius: 0.16
    height: 0.63
    color: '#16a085'
  - shape: cylinder
    center: [7.05, 1.94]
    radius: 0.29
    height: 0.75
    color: '#f1c40f'
  - shape: cylinder
    center: [2.47, 5.42]
    radius: 0.17
    height: 1.07
    color: '#27ae60'
  - shape: box
    center: [4.14, 7.73]
    size: [0.54, 0.53, 0.97]
    yaw_deg: 137.7
    color: '#16a085'
  - shape: box
    center: [0.34, 7.28]
    size: [0.62, 0.48, 0.9]
    yaw_deg: 92.9
    color: '#27ae60'
  - shape: box
    center: [3.93, 0.73]
    size: [0.49, 0.49, 0.87]
    yaw_deg: 111.9
    color: '#f1c40f'
  - shape: cylinder
    center: [1.43, 2.8]
    radius: 0.21
    height: 0.52
    color: '#c0392b'
  - shape: box
    center: [0.73, 0.38]
    size: [0.72, 0.54, 1.03]
    yaw_deg: -1.4
    color: '#16a085'
  - shape: box
    center: [2.58, 1.03]
    size: [0.87, 0.58, 0.97]
    yaw_deg: 90.2
    color: '#27ae60'
  - shape: box
    center: [0.29, 1.75]
    size: [1.0, 0.37, 1.88]
    yaw_deg: 90.2
    color: '#ecf0f1'
episodes:
- id: val-005/000
  start: [3.43, 6.58]
  start_heading_deg: 79.7
  goal: [5.73, 4.03]
- id: val-005/001
  start: [9.38, 5.58]
  start_heading_deg: -26.3
  goal: [1.93, 1.78]
- id: val-005/002
  start: [1.48, 5.18]
  start_heading_deg: 161.1
  goal: [6.73, 5.88]
- id: val-005/003
  start: [7.18, 3.43]
  start_heading_deg: -44.0
  goal: [0.73, 3.03]
- id: val-005/004
  start: [2.43, 3.98]
  start_heading_deg: -172.9
  goal: [11.73, 7.18]
- id: val-005/005
  start: [9.28, 2.38]
  start_heading_deg: 75.4
  goal: [13.98, 4.17]
- id: val-005/006
  start: [9.73, 8.18]
  start_heading_deg: -141.2
  goal: [9.03, 2.68]
- id: val-005/007
  start: [9.62, 2.48]
  start_heading_deg: 155.4
  goal: [5.88, 4.48]
- id: val-005/008
  start: [10.03, 1.93]
  start_heading_deg: -62.2
  goal: [13.38, 2.88]
- id: val-005/009
  start: [10.78, 7.58]
  start_heading_deg: 88.7
  goal: [13.43, 8.83]
- id: val-005/010
  start: [12.38, 2.12]
  start_heading_deg: 58.8
  goal: [1.83, 8.03]
- id: val-005/011
  start: [12.83, 4.28]
  start_heading_deg: -144.4
  goal: [10.48, 5.12]
- id: val-005/012
  start: [3.78, 5.43]
  start_heading_deg: -87.5
  goal: [7.23, 0.38]
- id: val-005/013
  start: [1.73, 4.53]
  start_heading_deg: 75.7
  goal: [10.73, 7.62]
- id: val-005/014
  start: [13.12, 8.78]
  start_heading_deg: 131.1
  goal: [11.33, 8.38]
- id: val-005/015
  start: [3.43, 3.23]
  start_heading_deg: -116.7
  goal: [0.83, 6.88]
- id: val-005/016
  start: [8.38, 8.12]
  start_heading_deg: 42.7
  goal: [12.78, 5.73]
- id: val-005/017
  start: [6.83, 7.62]
  start_heading_deg: -96.3
  goal: [13.03, 5.43]
- id: val-005/018
  start: [10.88, 1.18]
  start_heading_deg: -42.1
  goal: [4.62, 3.78]
- id: val-005/019
  start: [1.07, 8.83]
  start_heading_deg: -54.3
  goal: [13.12, 2.33]
