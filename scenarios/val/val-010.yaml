# generated: askhelp scenarios generate --style val --seed 202 (scene 10)
format: askhelp-scenario/1
name: val-010
split: val
scene:
  size: [13.9, 9.0]
  wall_height: 2.6
  wall_thickness: 0.15
  floor_color: '#7f8c8d'
  wall_color: '#8fa6b2'
  ceiling_color: '#fafafa'
  floor_texture: {kind: checker, color2: '#5f6969', scale: 1.0}
  wall_texture: {kind: tiles, color2: '#6b7c85', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [13.9, 0.0]
  - - [5.53, 2.69]
    - [8.02, 2.69]
  - - [0.0, 2.7]
    - [1.09, 2.7]
  - - [1.94, 2.7]
    - [3.68, 2.7]
  - - [4.51, 2.7]
    - [5.53, 2.7]
  - - [8.02, 3.02]
    - [9.22, 3.02]
  - - [10.12, 3.02]
    - [11.97, 3.02]
  - - [12.8, 3.02]
    - [13.9, 3.02]
  - - [0.0, 5.12]
    - [0.78, 5.12]
  - - [1.76, 5.12]
    - [4.1, 5.12]
  - - [4.91, 5.12]
    - [5.53, 5.12]
  - - [8.02, 5.43]
    - [9.58, 5.43]
  - - [10.46, 5.43]
    - [11.25, 5.43]
  - - [5.53, 6.09]
    - [6.02, 6.09]
  - - [6.85, 6.09]
    - [8.02, 6.09]
  - - [11.25, 6.4]
    - [12.43, 6.4]
  - - [13.26, 6.4]
    - [13.9, 6.4]
  - - [8.02, 6.55]
    - [10.08, 6.55]
  - - [10.92, 6.55]
    - [11.25, 6.55]
  - - [0.0, 9.0]
    - [13.9, 9.0]
  - - [0.0, 0.0]
    - [0.0, 9.0]
  - - [2.8, 2.7]
    - [2.8, 3.19]
  - - [2.8, 4.1]
    - [2.8, 5.12]
  - - [2.81, 5.12]
    - [2.81, 9.0]
  - - [2.89, 0.0]
    - [2.89, 2.7]
  - - [5.53, 0.0]
    - [5.53, 1.05]
  - - [5.53, 2.03]
    - [5.53, 6.93]
  - - [5.53, 7.88]
    - [5.53, 9.0]
  - - [8.02, 0.0]
    - [8.02, 7.09]
  - - [8.02, 8.02]
    - [8.02, 9.0]
  - - [11.14, 0.0]
    - [11.14, 3.02]
  - - [11.25, 3.02]
    - [11.25, 3.62]
  - - [11.25, 4.51]
    - [11.25, 7.53]
  - - [11.25, 8.5]
    - [11.25, 9.0]
  - - [13.9, 0.0]
    - [13.9, 9.0]
  obstacles:
  - shape: box
    center: [13.59, 7.72]
    size: [1.39, 0.4, 1.85]
    yaw_deg: 88.9
    color: '#f1c40f'
  - shape: box
    center: [8.75, 5.07]
    size: [0.66, 0.51, 1.03]
    yaw_deg: 1.7
    color: '#c0392b'
  - shape: box
    center: [12.37, 0.53]
    size: [2.16, 0.85, 0.8]
    yaw_deg: -0.5
    color: '#f1c40f'
  - shape: cylinder
    center: [7.31, 5.04]
    radius: 0.26
    height: 1.28
    color: '#f1c40f'
  - shape: cylinder
    center: [6.71, 2.09]
    radius: 0.17
    height: 1.22
    color: '#2e4a62'
  - shape: cylinder
    center: [6.73, 1.1]
    radius: 0.18
    height: 0.41
    color: '#8e44ad'
  - shape: box
    center: [2.47, 7.35]
    size: [0.9, 0.47, 1.23]
    yaw_deg: 92.9
    color: '#34495e'
  - shape: cylinder
    center: [4.27, 0.64]
    radius: 0.17
    height: 0.52
    color: '#ecf0f1'
  - shape: cylinder
    center: [3.43, 1.04]
    radius: 0.16
    height: 1.07
    color: '#ecf0f1'
  - shape: cylinder
    center: [4.43, 1.63]
    radius: 0.19
    height: 0.45
    color: '#34495e'
  - shape: box
    center: [0.33, 1.11]
    size: [1.09, 0.45, 1.05]
    yaw_deg: 90.9
    color: '#c0392b'
  - shape: box
    center: [2.04, 0.27]
    size: [0.98, 0.33, 1.28]
    yaw_deg: 2.4
    color: '#ecf0f1'
episodes:
- id: val-010/000
  start: [4.62, 5.78]
  start_heading_deg: 56.9
  goal: [7.93, 7.62]
- id: val-010/001
  start: [5.18, 7.12]
  start_heading_deg: -73.9
  goal: [7.62, 1.68]
- id: val-010/002
  start: [4.78, 1.98]
  start_heading_deg: 145.7
  goal: [11.88, 4.88]
- id: val-010/003
  start: [2.02, 8.47]
  start_heading_deg: -166.8
  goal: [4.03, 3.03]
- id: val-010/004
  start: [5.93, 7.78]
  start_heading_deg: 150.2
  goal: [2.43, 6.43]
- id: val-010/005
  start: [11.53, 2.38]
  start_heading_deg: 96.6
  goal: [9.43, 0.48]
- id: val-010/006
  start: [10.73, 8.62]
  start_heading_deg: 25.8
  goal: [8.38, 8.08]
- id: val-010/007
  start: [1.58, 6.78]
  start_heading_deg: 56.9
  goal: [9.28, 4.62]
- id: val-010/008
  start: [7.62, 3.23]
  start_heading_deg: 108.2
  goal: [11.62, 8.22]
- id: val-010/009
  start: [11.78, 5.78]
  start_heading_deg: 8.9
  goal: [9.43, 6.88]
- id: val-010/010
  start: [6.23, 3.28]
  start_heading_deg: -135.0
  goal: [11.62, 4.83]
- id: val-010/011
  start: [0.43, 5.73]
  start_heading_deg: 1.5
  goal: [7.18, 6.48]
- id: val-010/012
  start: [12.18, 4.33]
  start_heading_deg: -127.9
  goal: [9.73, 5.73]
- id: val-010/013
  start: [1.12, 6.03]
  start_heading_deg: 173.5
  goal: [4.38, 4.03]
- id: val-010/014
  start: [2.48, 5.73]
  start_heading_deg: -169.8
  goal: [8.68, 2.62]
- id: val-010/015
  start: [4.93, 3.88]
  start_heading_deg: -159.8
  goal: [11.62, 3.98]
- id: val-010/016
  start: [3.23, 3.98]
  start_heading_deg: 17.8
  goal: [13.23, 3.48]
- id: val-010/017
  start: [4.17, 6.78]
  start_heading_deg: -83.4
  goal: [1.33, 6.93]
- id: val-010/018
  start: [10.38, 3.78]
  start_heading_deg: -7.6
  goal: [1.62, 4.53]
- id: val-010/019
  start: [1.53, 2.58]
  start_heading_deg: -25.5
  goal: [12.23, 5.98]
