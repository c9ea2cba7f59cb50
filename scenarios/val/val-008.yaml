# generated: askhelp scenarios generate --style val --seed 202 (scene 8)
format: askhelp-scenario/1
name: val-008
split: val
scene:
  size: [14.4, 9.5]
  wall_height: 2.6
  wall_thickness: 0.15
  floor_color: '#9aa5ad'
  wall_color: '#c4ccd6'
  ceiling_color: '#e9eef2'
  floor_texture: {kind: tiles, color2: '#737b81', scale: 1.0}
  wall_texture: {kind: checker, color2: '#9399a0', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [14.4, 0.0]
  - - [0.0, 2.4]
    - [0.35, 2.4]
  - - [1.2, 2.4]
    - [5.17, 2.4]
  - - [5.17, 2.6]
    - [7.94, 2.6]
  - - [11.73, 3.21]
    - [14.4, 3.21]
  - - [0.0, 5.23]
    - [1.02, 5.23]
  - - [1.9, 5.23]
    - [4.01, 5.23]
  - - [4.81, 5.23]
    - [10.36, 5.23]
  - - [11.73, 6.55]
    - [12.21, 6.55]
  - - [13.09, 6.55]
    - [14.4, 6.55]
  - - [0.0, 9.5]
    - [14.4, 9.5]
  - - [0.0, 0.0]
    - [0.0, 9.5]
  - - [2.63, 2.4]
    - [2.63, 5.23]
  - - [3.67, 5.23]
    - [3.67, 5.76]
  - - [3.67, 6.58]
    - [3.67, 9.5]
  - - [5.17, 0.0]
    - [5.17, 1.05]
  - - [5.17, 1.94]
    - [5.17, 5.23]
  - - [6.61, 5.23]
    - [6.61, 6.01]
  - - [6.61, 6.93]
    - [6.61, 9.5]
  - - [7.76, 5.23]
    - [7.76, 6.35]
  - - [7.76, 7.25]
    - [7.76, 9.5]
  - - [7.94, 0.0]
    - [7.94, 0.5]
  - - [7.94, 1.33]
    - [7.94, 3.22]
  - - [7.94, 4.17]
    - [7.94, 5.23]
  - - [10.36, 0.0]
    - [10.36, 3.11]
  - - [10.36, 3.93]
    - [10.36, 7.75]
  - - [10.36, 8.56]
    - [10.36, 9.5]
  - - [11.73, 0.0]
    - [11.73, 1.51]
  - - [11.73, 2.39]
    - [11.73, 4.75]
  - - [11.73, 5.56]
    - [11.73, 6.92]
  - - [11.73, 7.9]
    - [11.73, 9.5]
  - - [14.4, 0.0]
    - [14.4, 9.5]
  obstacles:
  - shape: box
    center: [13.13, 3.77]
    size: [2.09, 0.92, 0.85]
    yaw_deg: -2.4
    color: '#ecf0f1'
  - shape: box
    center: [9.47, 9.11]
    size: [0.9, 0.58, 1.24]
    yaw_deg: 1.6
    color: '#8e44ad'
  - shape: box
    center: [5.03, 8.83]
    size: [1.95, 1.12, 0.61]
    yaw_deg: -2.1
    color: '#c0392b'
  - shape: cylinder
    center: [1.22, 7.64]
    radius: 0.17
    height: 0.59
    color: '#2e4a62'
  - shape: box
    center: [0.39, 6.66]
    size: [0.97, 0.57, 1.03]
    yaw_deg: 88.7
    color: '#27ae60'
  - shape: box
    center: [9.29, 4.47]
    size: [0.49, 0.46, 0.87]
    yaw_deg: 7.9
    color: '#34495e'
  - shape: box
    center: [9.1, 2.01]
    size: [0.52, 0.5, 0.99]
    yaw_deg: 24.3
    color: '#f1c40f'
  - shape: cylinder
    center: [9.95, 0.81]
    radius: 0.17
    height: 0.89
    color: '#f1c40f'
  - shape: box
    center: [6.4, 0.38]
    size: [0.96, 0.54, 1.13]
    yaw_deg: 1.1
    color: '#16a085'
  - shape: cylinder
    center: [3.68, 3.33]
    radius: 0.2
    height: 0.7
    color: '#8e44ad'
  - shape: cylinder
    center: [3.54, 4.24]
    radius: 0.15
    height: 0.98
    color: '#2e4a62'
  - shape: cylinder
    center: [0.48, 1.15]
    radius: 0.22
    height: 1.0
    color: '#34495e'
  - shape: box
    center: [2.45, 2.07]
    size: [0.78, 0.45, 1.16]
    yaw_deg: -0.3
    color: '#27ae60'
  - shape: cylinder
    center: [3.58, 1.3]
    radius: 0.29
    height: 1.24
    color: '#16a085'
  - shape: box
    center: [1.99, 0.5]
    size: [0.49, 0.5, 0.96]
    yaw_deg: 139.1
    color: '#34495e'
episodes:
- id: val-008/000
  start: [2.93, 8.83]
  start_heading_deg: 8.1
  goal: [13.53, 8.53]
- id: val-008/001
  start: [2.62, 8.18]
  start_heading_deg: 19.9
  goal: [13.18, 7.68]
- id: val-008/002
  start: [12.28, 0.73]
  start_heading_deg: 113.4
  goal: [1.58, 8.88]
- id: val-008/003
  start: [4.03, 0.58]
  start_heading_deg: -65.1
  goal: [9.12, 8.53]
- id: val-008/004
  start: [0.33, 2.78]
  start_heading_deg: -76.8
  goal: [4.62, 4.33]
- id: val-008/005
  start: [10.93, 3.88]
  start_heading_deg: -72.6
  goal: [2.27, 6.53]
- id: val-008/006
  start: [4.88, 5.58]
  start_heading_deg: 70.3
  goal: [10.93, 4.48]
- id: val-008/007
  start: [3.18, 2.08]
  start_heading_deg: -51.0
  goal: [12.98, 6.98]
- id: val-008/008
  start: [8.83, 7.78]
  start_heading_deg: 20.7
  goal: [13.68, 2.68]
- id: val-008/009
  start: [2.78, 7.73]
  start_heading_deg: -13.1
  goal: [3.98, 6.58]
- id: val-008/010
  start: [3.68, 2.08]
  start_heading_deg: -176.9
  goal: [10.98, 0.78]
- id: val-008/011
  start: [7.23, 7.23]
  start_heading_deg: 62.0
  goal: [9.53, 1.53]
- id: val-008/012
  start: [13.53, 0.68]
  start_heading_deg: -122.2
  goal: [5.43, 6.68]
- id: val-008/013
  start: [1.43, 1.33]
  start_heading_deg: -63.5
  goal: [5.08, 6.88]
- id: val-008/014
  start: [7.18, 2.08]
  start_heading_deg: 62.3
  goal: [1.38, 4.12]
- id: val-008/015
  start: [13.03, 5.58]
  start_heading_deg: -84.6
  goal: [9.08, 7.23]
- id: val-008/016
  start: [9.08, 0.58]
  start_heading_deg: 45.6
  goal: [13.28, 5.08]
- id: val-008/017
  start: [13.08, 1.48]
  start_heading_deg: -125.7
  goal: [4.28, 7.62]
- id: val-008/018
  start: [9.58, 8.18]
  start_heading_deg: -43.4
  goal: [7.28, 0.33]
- id: val-008/019
  start: [6.28, 3.53]
  start_heading_deg: -69.8
  goal: [7.33, 7.62]
