# generated: askhelp scenarios generate --style val --seed 202 (scene 6)
format: askhelp-scenario/1
name: val-006
split: val
scene:
  size: [12.1, 12.5]
  wall_height: 2.6
  wall_thickness: 0.15
  floor_color: '#b0b7a4'
  wall_color: '#9fb0bd'
  ceiling_color: '#e9eef2'
  floor_texture: {kind: tiles, color2: '#84897b', scale: 1.0}
  wall_texture: {kind: checker, color2: '#77848d', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [12.1, 0.0]
  - - [8.86, 2.42]
    - [9.88, 2.42]
  - - [10.79, 2.42]
    - [12.1, 2.42]
  - - [4.53, 2.87]
    - [8.86, 2.87]
  - - [0.0, 4.33]
    - [2.22, 4.33]
  - - [3.11, 4.33]
    - [4.53, 4.33]
  - - [8.86, 4.89]
    - [12.1, 4.89]
  - - [0.0, 5.6]
    - [2.11, 5.6]
  - - [3.02, 5.6]
    - [4.53, 5.6]
  - - [4.53, 7.08]
    - [6.33, 7.08]
  - - [7.26, 7.08]
    - [8.86, 7.08]
  - - [8.86, 7.59]
    - [12.1, 7.59]
  - - [0.0, 10.08]
    - [1.03, 10.08]
  - - [1.97, 10.08]
    - [6.52, 10.08]
  - - [7.47, 10.08]
    - [12.1, 10.08]
  - - [0.0, 12.5]
    - [12.1, 12.5]
  - - [0.0, 0.0]
    - [0.0, 12.5]
  - - [4.53, 0.0]
    - [4.53, 3.17]
  - - [4.53, 4.03]
    - [4.53, 10.08]
  - - [4.81, 10.08]
    - [4.81, 12.5]
  - - [8.86, 0.0]
    - [8.86, 0.99]
  - - [8.86, 1.95]
    - [8.86, 3.36]
  - - [8.86, 4.33]
    - [8.86, 5.67]
  - - [8.86, 6.53]
    - [8.86, 7.92]
  - - [8.86, 8.75]
    - [8.86, 10.08]
  - - [9.09, 10.08]
    - [9.09, 11.0]
  - - [9.09, 11.83]
    - [9.09, 12.5]
  - - [12.1, 0.0]
    - [12.1, 12.5]
  obstacles:
  - shape: box
    center: [11.4, 11.25]
    size: [2.03, 1.19, 0.61]
    yaw_deg: 90.3
    color: '#16a085'
  - shape: box
    center: [1.77, 11.43]
    size: [1.24, 0.66, 0.74]
    yaw_deg: 171.4
    color: '#c0392b'
  - shape: box
    center: [10.84, 8.25]
    size: [2.08, 1.1, 0.57]
    yaw_deg: 2.7
    color: '#f1c40f'
  - shape: cylinder
    center: [9.46, 9.75]
    radius: 0.19
    height: 0.52
    color: '#ecf0f1'
  - shape: cylinder
    center: [10.35, 9.66]
    radius: 0.16
    height: 0.6
    color: '#34495e'
  - shape: box
    center: [11.51, 1.03]
    size: [0.55, 0.51, 0.88]
    yaw_deg: 170.1
    color: '#34495e'
  - shape: cylinder
    center: [10.56, 1.37]
    radius: 0.2
    height: 0.67
    color: '#16a085'
  - shape: cylinder
    center: [9.82, 0.68]
    radius: 0.16
    height: 0.69
    color: '#16a085'
  - shape: box
    center: [5.04, 8.3]
    size: [2.15, 0.81, 0.84]
    yaw_deg: 88.3
    color: '#2e4a62'
  - shape: cylinder
    center: [7.82, 7.77]
    radius: 0.23
    height: 0.56
    color: '#ecf0f1'
  - shape: box
    center: [7.34, 8.8]
    size: [0.46, 0.51, 0.92]
    yaw_deg: 56.3
    color: '#c0392b'
  - shape: cylinder
    center: [5.54, 5.31]
    radius: 0.24
    height: 0.53
    color: '#c0392b'
  - shape: box
    center: [7.21, 3.2]
    size: [1.68, 0.44, 1.87]
    yaw_deg: -0.8
    color: '#27ae60'
  - shape: box
    center: [5.95, 4.15]
    size: [0.47, 0.46, 1.0]
    yaw_deg: 72.0
    color: '#ecf0f1'
  - shape: box
    center: [1.44, 7.31]
    size: [0.54, 0.45, 0.89]
    yaw_deg: 48.3
    color: '#ecf0f1'
  - shape: cylinder
    center: [3.33, 9.34]
    radius: 0.15
    height: 0.51
    color: '#16a085'
  - shape: box
    center: [3.16, 1.02]
    size: [1.19, 0.79, 0.74]
    yaw_deg: 24.6
    color: '#f1c40f'
episodes:
- id: val-006/000
  start: [5.68, 1.23]
  start_heading_deg: 164.1
  goal: [7.83, 9.22]
- id: val-006/001
  start: [2.02, 1.58]
  start_heading_deg: 7.6
  goal: [1.58, 5.03]
- id: val-006/002
  start: [1.68, 2.53]
  start_heading_deg: 163.5
  goal: [10.58, 10.88]
- id: val-006/003
  start: [6.23, 10.98]
  start_heading_deg: 70.2
  goal: [8.93, 5.98]
- id: val-006/004
  start: [4.98, 1.48]
  start_heading_deg: 103.2
  goal: [9.93, 9.12]
- id: val-006/005
  start: [9.73, 5.78]
  start_heading_deg: 162.4
  goal: [3.38, 7.18]
- id: val-006/006
  start: [0.58, 5.12]
  start_heading_deg: 179.2
  goal: [6.48, 6.03]
- id: val-006/007
  start: [9.98, 9.08]
  start_heading_deg: 132.6
  goal: [7.23, 4.73]
- id: val-006/008
  start: [10.88, 5.73]
  start_heading_deg: -3.5
  goal: [0.53, 7.38]
- id: val-006/009
  start: [8.83, 1.33]
  start_heading_deg: -135.8
  goal: [7.18, 4.08]
- id: val-006/010
  start: [2.98, 7.33]
  start_heading_deg: -10.7
  goal: [7.62, 4.12]
- id: val-006/011
  start: [1.73, 9.03]
  start_heading_deg: -26.3
  goal: [8.22, 1.28]
- id: val-006/012
  start: [10.28, 4.12]
  start_heading_deg: 16.3
  goal: [6.28, 11.12]
- id: val-006/013
  start: [4.28, 11.48]
  start_heading_deg: -155.0
  goal: [11.78, 6.12]
- id: val-006/014
  start: [2.98, 7.88]
  start_heading_deg: -116.7
  goal: [6.08, 5.23]
- id: val-006/015
  start: [1.43, 8.62]
  start_heading_deg: 32.6
  goal: [6.78, 6.43]
- id: val-006/016
  start: [2.27, 4.78]
  start_heading_deg: 131.1
  goal: [5.98, 9.62]
- id: val-006/017
  start: [8.93, 3.73]
  start_heading_deg: 4.4
  goal: [0.98, 11.88]
- id: val-006/018
  start: [3.18, 11.43]
  start_heading_deg: -116.6
  goal: [2.73, 3.23]
- id: val-006/019
  start: [6.38, 8.43]
  start_heading_deg: 130.8
  goal: [0.48, 6.62]
