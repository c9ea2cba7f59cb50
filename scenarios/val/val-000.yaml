# generated: askhelp scenarios generate --style val --seed 202 (scene 0)
format: askhelp-scenario/1
name: val-000
split: val
scene:
  size: [15.3, 11.0]
  wall_height: 2.6
  wall_thickness: 0.15
  floor_color: '#d2cfc6'
  wall_color: '#b7cbbf'
  ceiling_color: '#fafafa'
  floor_texture: {kind: tiles, color2: '#9d9b94', scale: 1.0}
  wall_texture: {kind: tiles, color2: '#89988f', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [15.3, 0.0]
  - - [8.33, 2.4]
    - [12.48, 2.4]
  - - [14.18, 2.4]
    - [15.3, 2.4]
  - - [0.0, 4.0]
    - [2.47, 4.0]
  - - [3.32, 4.0]
    - [6.93, 4.0]
  - - [7.74, 4.0]
    - [8.33, 4.0]
  - - [8.33, 4.8]
    - [13.11, 4.8]
  - - [13.94, 4.8]
    - [15.3, 4.8]
  - - [0.0, 5.15]
    - [0.81, 5.15]
  - - [1.71, 5.15]
    - [6.29, 5.15]
  - - [7.29, 5.15]
    - [8.33, 5.15]
  - - [0.0, 7.73]
    - [4.35, 7.73]
  - - [8.33, 7.74]
    - [13.09, 7.74]
  - - [13.98, 7.74]
    - [15.3, 7.74]
  - - [5.74, 8.2]
    - [8.33, 8.2]
  - - [0.0, 11.0]
    - [15.3, 11.0]
  - - [0.0, 0.0]
    - [0.0, 11.0]
  - - [4.35, 5.15]
    - [4.35, 6.52]
  - - [4.35, 7.36]
    - [4.35, 9.79]
  - - [4.35, 10.62]
    - [4.35, 11.0]
  - - [4.39, 0.0]
    - [4.39, 1.7]
  - - [4.39, 2.59]
    - [4.39, 4.0]
  - - [5.74, 0.0]
    - [5.74, 4.0]
  - - [5.74, 5.15]
    - [5.74, 6.96]
  - - [5.74, 7.84]
    - [5.74, 8.87]
  - - [5.74, 9.82]
    - [5.74, 11.0]
  - - [8.33, 0.0]
    - [8.33, 0.65]
  - - [8.33, 1.47]
    - [8.33, 2.73]
  - - [8.33, 3.68]
    - [8.33, 6.53]
  - - [8.33, 7.43]
    - [8.33, 11.0]
  - - [11.51, 4.8]
    - [11.51, 6.12]
  - - [11.51, 6.93]
    - [11.51, 7.74]
  - - [12.04, 0.0]
    - [12.04, 1.15]
  - - [12.04, 2.0]
    - [12.04, 2.86]
  - - [12.04, 4.13]
    - [12.04, 4.8]
  - - [12.57, 7.74]
    - [12.57, 9.01]
  - - [12.57, 9.92]
    - [12.57, 11.0]
  - - [12.63, 4.8]
    - [12.63, 5.81]
  - - [12.63, 6.64]
    - [12.63, 7.74]
  - - [15.3, 0.0]
    - [15.3, 11.0]
  obstacles:
  - shape: box
    center: [11.57, 10.72]
    size: [1.46, 0.34, 1.2]
    yaw_deg: -0.4
    color: '#27ae60'
  - shape: box
    center: [10.04, 3.64]
    size: [1.47, 0.66, 0.75]
    yaw_deg: 106.3
    color: '#34495e'
  - shape: box
    center: [9.68, 1.45]
    size: [0.5, 0.46, 0.88]
    yaw_deg: 98.3
    color: '#27ae60'
  - shape: cylinder
    center: [10.23, 0.4]
    radius: 0.19
    height: 0.64
    color: '#16a085'
  - shape: cylinder
    center: [4.61, 4.74]
    radius: 0.18
    height: 0.61
    color: '#16a085'
  - shape: cylinder
    center: [5.71, 4.58]
    radius: 0.2
    height: 0.55
    color: '#2e4a62'
  - shape: cylinder
    center: [4.95, 8.35]
    radius: 0.23
    height: 0.55
    color: '#c0392b'
  - shape: cylinder
    center: [7.25, 6.88]
    radius: 0.24
    height: 0.54
    color: '#f1c40f'
  - shape: box
    center: [2.06, 8.13]
    size: [1.2, 0.59, 1.32]
    yaw_deg: -2.0
    color: '#c0392b'
  - shape: box
    center: [1.83, 10.69]
    size: [1.63, 0.41, 1.76]
    yaw_deg: 0.9
    color: '#ecf0f1'
  - shape: cylinder
    center: [3.57, 5.92]
    radius: 0.27
    height: 1.06
    color: '#34495e'
  - shape: box
    center: [0.33, 5.99]
    size: [0.67, 0.45, 1.15]
    yaw_deg: 89.8
    color: '#ecf0f1'
  - shape: cylinder
    center: [5.1, 2.95]
    radius: 0.16
    height: 0.57
    color: '#c0392b'
  - shape: box
    center: [0.73, 3.68]
    size: [1.08, 0.43, 1.69]
    yaw_deg: -2.6
    color: '#ecf0f1'
  - shape: box
    center: [2.1, 0.65]
    size: [0.51, 0.51, 0.95]
    yaw_deg: 97.7
    color: '#ecf0f1'
  - shape: box
    center: [0.54, 1.24]
    size: [1.79, 0.86, 0.84]
    yaw_deg: 89.6
    color: '#27ae60'
episodes:
- id: val-000/000
  start: [12.18, 9.03]
  start_heading_deg: 119.7
  goal: [3.83, 9.08]
- id: val-000/001
  start: [13.68, 3.48]
  start_heading_deg: -90.7
  goal: [6.83, 2.78]
- id: val-000/002
  start: [14.33, 10.23]
  start_heading_deg: -6.7
  goal: [7.23, 10.43]
- id: val-000/003
  start: [11.53, 0.98]
  start_heading_deg: -0.6
  goal: [10.62, 4.42]
- id: val-000/004
  start: [2.78, 6.38]
  start_heading_deg: -95.2
  goal: [4.38, 2.02]
- id: val-000/005
  start: [3.28, 3.28]
  start_heading_deg: 31.4
  goal: [9.88, 6.28]
- id: val-000/006
  start: [9.18, 5.93]
  start_heading_deg: 25.1
  goal: [12.33, 9.43]
- id: val-000/007
  start: [12.43, 6.23]
  start_heading_deg: 176.9
  goal: [3.93, 1.58]
- id: val-000/008
  start: [2.48, 2.43]
  start_heading_deg: -71.0
  goal: [3.12, 5.62]
- id: val-000/009
  start: [11.08, 0.58]
  start_heading_deg: 58.2
  goal: [0.48, 4.83]
- id: val-000/010
  start: [2.83, 3.28]
  start_heading_deg: 106.7
  goal: [5.12, 10.43]
- id: val-000/011
  start: [13.68, 1.98]
  start_heading_deg: 68.4
  goal: [1.23, 9.08]
- id: val-000/012
  start: [9.03, 8.93]
  start_heading_deg: 5.0
  goal: [13.12, 4.28]
- id: val-000/013
  start: [4.03, 0.83]
  start_heading_deg: 92.5
  goal: [5.38, 1.83]
- id: val-000/014
  start: [8.78, 3.03]
  start_heading_deg: 62.3
  goal: [12.18, 5.62]
- id: val-000/015
  start: [10.33, 9.62]
  start_heading_deg: -16.7
  goal: [7.38, 8.62]
- id: val-000/016
  start: [13.03, 3.43]
  start_heading_deg: 33.5
  goal: [1.78, 2.12]
- id: val-000/017
  start: [13.18, 8.93]
  start_heading_deg: 55.4
  goal: [3.68, 7.28]
- id: val-000/018
  start: [9.38, 2.93]
  start_heading_deg: -83.1
  goal: [6.78, 0.83]
- id: val-000/019
  start: [0.68, 8.68]
  start_heading_deg: 68.5
  goal: [14.33, 8.47]
