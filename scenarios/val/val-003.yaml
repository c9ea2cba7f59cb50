# generated: askhelp scenarios generate --style val --seed 202 (scene 3)
format: askhelp-scenario/1
name: val-003
split: val
scene:
  size: [13.4, 11.4]
  wall_height: 2.6
  wall_thickness: 0.15
  floor_color: '#c9c9c9'
  wall_color: '#9fb0bd'
  ceiling_color: '#fafafa'
  floor_texture: {kind: tiles, color2: '#969696', scale: 1.0}
  wall_texture: {kind: stripes, color2: '#77848d', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [13.4, 0.0]
  - - [9.95, 3.67]
    - [13.4, 3.67]
  - - [0.0, 4.29]
    - [1.1, 4.29]
  - - [2.0, 4.29]
    - [4.37, 4.29]
  - - [5.36, 4.29]
    - [6.45, 4.29]
  - - [7.27, 4.29]
    - [8.58, 4.29]
  - - [9.95, 4.83]
    - [10.28, 4.83]
  - - [11.24, 4.83]
    - [13.4, 4.83]
  - - [0.0, 5.46]
    - [0.7, 5.46]
  - - [4.4, 5.46]
    - [7.21, 5.46]
  - - [8.09, 5.46]
    - [8.58, 5.46]
  - - [9.95, 7.7]
    - [11.26, 7.7]
  - - [12.13, 7.7]
    - [13.4, 7.7]
  - - [5.85, 7.92]
    - [8.58, 7.92]
  - - [0.0, 8.6]
    - [4.73, 8.6]
  - - [9.95, 8.86]
    - [11.88, 8.86]
  - - [12.76, 8.86]
    - [13.4, 8.86]
  - - [0.0, 11.4]
    - [13.4, 11.4]
  - - [0.0, 0.0]
    - [0.0, 11.4]
  - - [3.47, 0.0]
    - [3.47, 4.29]
  - - [4.73, 5.46]
    - [4.73, 9.09]
  - - [4.73, 9.99]
    - [4.73, 11.4]
  - - [5.85, 5.46]
    - [5.85, 6.51]
  - - [5.85, 7.38]
    - [5.85, 8.24]
  - - [5.85, 9.23]
    - [5.85, 11.4]
  - - [5.99, 0.0]
    - [5.99, 4.29]
  - - [8.58, 0.0]
    - [8.58, 2.93]
  - - [8.58, 3.84]
    - [8.58, 6.28]
  - - [8.58, 7.09]
    - [8.58, 8.9]
  - - [8.58, 9.77]
    - [8.58, 11.4]
  - - [9.95, 0.0]
    - [9.95, 2.22]
  - - [9.95, 3.17]
    - [9.95, 6.29]
  - - [9.95, 7.12]
    - [9.95, 11.4]
  - - [13.4, 0.0]
    - [13.4, 11.4]
  obstacles:
  - shape: cylinder
    center: [9.47, 8.78]
    radius: 0.17
    height: 0.59
    color: '#2e4a62'
  - shape: box
    center: [12.29, 11.08]
    size: [1.66, 0.42, 1.25]
    yaw_deg: -2.7
    color: '#ecf0f1'
  - shape: cylinder
    center: [12.55, 6.21]
    radius: 0.25
    height: 0.5
    color: '#34495e'
  - shape: cylinder
    center: [12.69, 7.32]
    radius: 0.2
    height: 0.69
    color: '#ecf0f1'
  - shape: box
    center: [11.68, 1.15]
    size: [0.49, 0.49, 0.94]
    yaw_deg: 101.8
    color: '#27ae60'
  - shape: box
    center: [12.71, 1.64]
    size: [0.48, 0.46, 0.86]
    yaw_deg: 61.9
    color: '#34495e'
  - shape: cylinder
    center: [11.71, 3.31]
    radius: 0.22
    height: 0.56
    color: '#2e4a62'
  - shape: cylinder
    center: [7.0, 10.42]
    radius: 0.17
    height: 0.48
    color: '#8e44ad'
  - shape: cylinder
    center: [8.06, 10.79]
    radius: 0.19
    height: 0.62
    color: '#16a085'
  - shape: box
    center: [7.33, 7.57]
    size: [1.03, 0.48, 0.99]
    yaw_deg: 0.9
    color: '#16a085'
  - shape: box
    center: [0.39, 9.83]
    size: [0.8, 0.57, 1.03]
    yaw_deg: 92.5
    color: '#27ae60'
  - shape: box
    center: [1.97, 7.88]
    size: [2.01, 1.23, 0.62]
    yaw_deg: 1.7
    color: '#c0392b'
  - shape: cylinder
    center: [6.48, 3.1]
    radius: 0.24
    height: 0.64
    color: '#8e44ad'
  - shape: box
    center: [7.17, 0.76]
    size: [1.96, 1.3, 0.53]
    yaw_deg: -2.4
    color: '#ecf0f1'
  - shape: box
    center: [4.63, 0.62]
    size: [2.05, 1.04, 0.63]
    yaw_deg: -0.5
    color: '#c0392b'
  - shape: box
    center: [1.15, 0.51]
    size: [2.04, 0.81, 0.76]
    yaw_deg: -0.0
    color: '#16a085'
  - shape: box
    center: [0.39, 2.49]
    size: [1.09, 0.58, 1.15]
    yaw_deg: 89.8
    color: '#ecf0f1'
episodes:
- id: val-003/000
  start: [11.03, 11.03]
  start_heading_deg: 34.3
  goal: [2.88, 1.68]
- id: val-003/001
  start: [3.88, 2.93]
  start_heading_deg: 49.9
  goal: [2.83, 4.88]
- id: val-003/002
  start: [6.98, 9.03]
  start_heading_deg: 56.5
  goal: [4.12, 6.08]
- id: val-003/003
  start: [1.48, 6.38]
  start_heading_deg: -63.2
  goal: [9.43, 7.23]
- id: val-003/004
  start: [4.42, 3.62]
  start_heading_deg: -138.9
  goal: [4.28, 9.38]
- id: val-003/005
  start: [4.23, 10.08]
  start_heading_deg: 139.1
  goal: [11.68, 9.68]
- id: val-003/006
  start: [9.53, 3.78]
  start_heading_deg: 136.8
  goal: [1.88, 10.43]
- id: val-003/007
  start: [1.12, 8.97]
  start_heading_deg: -80.1
  goal: [11.43, 6.08]
- id: val-003/008
  start: [2.98, 10.18]
  start_heading_deg: 94.3
  goal: [9.58, 10.38]
- id: val-003/009
  start: [2.88, 10.08]
  start_heading_deg: -110.9
  goal: [9.43, 5.62]
- id: val-003/010
  start: [6.28, 4.83]
  start_heading_deg: 33.0
  goal: [4.23, 1.93]
- id: val-003/011
  start: [7.98, 3.33]
  start_heading_deg: 124.1
  goal: [4.23, 2.08]
- id: val-003/012
  start: [10.78, 8.12]
  start_heading_deg: -116.5
  goal: [0.53, 3.62]
- id: val-003/013
  start: [12.33, 9.62]
  start_heading_deg: 141.7
  goal: [0.53, 4.88]
- id: val-003/014
  start: [3.93, 6.58]
  start_heading_deg: 5.6
  goal: [5.33, 5.08]
- id: val-003/015
  start: [2.78, 4.67]
  start_heading_deg: 16.3
  goal: [0.98, 9.98]
- id: val-003/016
  start: [10.28, 7.28]
  start_heading_deg: -129.0
  goal: [9.28, 9.43]
- id: val-003/017
  start: [11.08, 0.53]
  start_heading_deg: -47.8
  goal: [5.12, 8.97]
- id: val-003/018
  start: [2.98, 2.83]
  start_heading_deg: 70.2
  goal: [7.53, 4.78]
- id: val-003/019
  start: [1.78, 9.38]
  start_heading_deg: 73.7
  goal: [2.43, 6.08]
