# generated: askhelp scenarios generate --style val --seed 505 (scene 1)
format: askhelp-scenario/1
name: test-001
split: test
scene:
  size: [14.9, 9.5]
  wall_height: 2.6
  wall_thickness: 0.15
  floor_color: '#9aa5ad'
  wall_color: '#a9c3d1'
  ceiling_color: '#e9eef2'
  floor_texture: {kind: tiles, color2: '#737b81', scale: 1.0}
  wall_texture: {kind: tiles, color2: '#7e929c', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [14.9, 0.0]
  - - [0.0, 3.35]
    - [6.19, 3.35]
  - - [7.16, 3.35]
    - [8.26, 3.35]
  - - [8.26, 4.48]
    - [8.85, 4.48]
  - - [9.77, 4.48]
    - [12.66, 4.48]
  - - [13.49, 4.48]
    - [14.9, 4.48]
  - - [0.0, 5.79]
    - [1.0, 5.79]
  - - [1.9, 5.79]
    - [2.89, 5.79]
  - - [8.26, 5.8]
    - [8.67, 5.8]
  - - [9.57, 5.8]
    - [11.52, 5.8]
  - - [14.49, 5.8]
    - [14.9, 5.8]
  - - [2.89, 7.01]
    - [3.62, 7.01]
  - - [4.61, 7.01]
    - [6.24, 7.01]
  - - [7.24, 7.01]
    - [8.26, 7.01]
  - - [0.0, 7.05]
    - [1.49, 7.05]
  - - [2.49, 7.05]
    - [2.89, 7.05]
  - - [0.0, 9.5]
    - [14.9, 9.5]
  - - [0.0, 0.0]
    - [0.0, 9.5]
  - - [2.45, 0.0]
    - [2.45, 1.97]
  - - [2.45, 2.8]
    - [2.45, 3.35]
  - - [2.89, 3.35]
    - [2.89, 4.55]
  - - [2.89, 5.46]
    - [2.89, 9.5]
  - - [3.7, 0.0]
    - [3.7, 2.09]
  - - [3.7, 2.97]
    - [3.7, 3.35]
  - - [5.64, 7.01]
    - [5.64, 7.71]
  - - [5.64, 8.61]
    - [5.64, 9.5]
  - - [5.67, 3.35]
    - [5.67, 7.01]
  - - [8.26, 0.0]
    - [8.26, 1.04]
  - - [8.26, 1.89]
    - [8.26, 8.13]
  - - [8.26, 9.09]
    - [8.26, 9.5]
  - - [10.68, 5.8]
    - [10.68, 9.5]
  - - [11.14, 0.0]
    - [11.14, 4.48]
  - - [14.9, 0.0]
    - [14.9, 9.5]
  obstacles:
  - shape: box
    center: [12.77, 8.8]
    size: [1.97, 1.19, 0.62]
    yaw_deg: -1.0
    color: '#f1c40f'
  - shape: box
    center: [10.98, 8.55]
    size: [0.86, 0.39, 1.8]
    yaw_deg: 89.9
    color: '#c0392b'
  - shape: box
    center: [11.78, 6.7]
    size: [0.97, 0.64, 0.77]
    yaw_deg: 43.2
    color: '#34495e'
  - shape: box
    center: [14.58, 8.59]
    size: [1.55, 0.42, 1.8]
    yaw_deg: 90.7
    color: '#f1c40f'
  - shape: box
    center: [13.55, 7.33]
    size: [0.47, 0.51, 0.86]
    yaw_deg: 76.2
    color: '#27ae60'
  - shape: box
    center: [9.86, 8.66]
    size: [0.48, 0.48, 0.89]
    yaw_deg: 26.3
    color: '#2e4a62'
  - shape: cylinder
    center: [13.56, 2.43]
    radius: 0.19
    height: 1.16
    color: '#ecf0f1'
  - shape: box
    center: [13.57, 0.34]
    size: [1.14, 0.47, 0.92]
    yaw_deg: -0.5
    color: '#27ae60'
  - shape: box
    center: [14.59, 1.86]
    size: [1.56, 0.4, 1.37]
    yaw_deg: 92.8
    color: '#f1c40f'
  - shape: box
    center: [9.53, 2.22]
    size: [0.49, 0.45, 0.94]
    yaw_deg: 77.3
    color: '#16a085'
  - shape: box
    center: [9.94, 0.55]
    size: [1.67, 0.89, 0.87]
    yaw_deg: -1.0
    color: '#34495e'
  - shape: cylinder
    center: [6.59, 8.94]
    radius: 0.23
    height: 0.53
    color: '#c0392b'
  - shape: box
    center: [3.19, 8.19]
    size: [1.19, 0.38, 1.62]
    yaw_deg: 88.7
    color: '#ecf0f1'
  - shape: box
    center: [4.47, 9.14]
    size: [1.03, 0.51, 1.36]
    yaw_deg: -0.4
    color: '#f1c40f'
  - shape: cylinder
    center: [4.57, 8.02]
    radius: 0.19
    height: 1.26
    color: '#8e44ad'
  - shape: cylinder
    center: [6.3, 4.91]
    radius: 0.23
    height: 0.52
    color: '#27ae60'
  - shape: box
    center: [1.54, 8.51]
    size: [0.47, 0.49, 0.87]
    yaw_deg: 69.3
    color: '#27ae60'
  - shape: box
    center: [0.71, 3.7]
    size: [0.99, 0.48, 1.0]
    yaw_deg: 1.8
    color: '#ecf0f1'
  - shape: box
    center: [5.8, 2.61]
    size: [0.52, 0.51, 0.87]
    yaw_deg: 135.7
    color: '#2e4a62'
  - shape: cylinder
    center: [7.26, 0.88]
    radius: 0.16
    height: 0.45
    color: '#f1c40f'
  - shape: box
    center: [5.6, 0.34]
    size: [0.89, 0.47, 1.33]
    yaw_deg: 0.5
    color: '#34495e'
  - shape: cylinder
    center: [4.75, 1.19]
    radius: 0.21
    height: 0.69
    color: '#ecf0f1'
episodes:
- id: test-001/000
  start: [6.73, 6.23]
  start_heading_deg: -42.8
  goal: [10.58, 4.12]
- id: test-001/001
  start: [8.38, 8.68]
  start_heading_deg: 72.4
  goal: [3.43, 4.42]
- id: test-001/002
  start: [3.23, 4.93]
  start_heading_deg: -137.7
  goal: [4.88, 0.33]
- id: test-001/003
  start: [3.93, 7.08]
  start_heading_deg: -46.6
  goal: [5.98, 6.43]
- id: test-001/004
  start: [2.08, 7.83]
  start_heading_deg: 144.8
  goal: [9.83, 7.18]
- id: test-001/005
  start: [4.98, 5.78]
  start_heading_deg: -111.3
  goal: [6.88, 4.08]
- id: test-001/006
  start: [1.43, 1.07]
  start_heading_deg: 41.0
  goal: [13.12, 6.03]
- id: test-001/007
  start: [7.53, 1.68]
  start_heading_deg: -163.9
  goal: [0.62, 6.53]
- id: test-001/008
  start: [12.48, 3.33]
  start_heading_deg: -149.0
  goal: [3.38, 2.58]
- id: test-001/009
  start: [1.48, 0.93]
  start_heading_deg: -18.9
  goal: [13.08, 6.38]
- id: test-001/010
  start: [4.58, 4.78]
  start_heading_deg: 104.9
  goal: [0.98, 0.33]
- id: test-001/011
  start: [3.93, 6.03]
  start_heading_deg: 64.6
  goal: [11.12, 6.28]
- id: test-001/012
  start: [8.88, 3.73]
  start_heading_deg: -167.8
  goal: [1.88, 2.68]
- id: test-001/013
  start: [13.78, 1.62]
  start_heading_deg: -54.2
  goal: [7.68, 3.88]
- id: test-001/014
  start: [1.62, 0.62]
  start_heading_deg: 140.2
  goal: [11.48, 5.33]
- id: test-001/015
  start: [12.58, 3.38]
  start_heading_deg: -62.8
  goal: [12.43, 5.43]
- id: test-001/016
  start: [1.62, 6.62]
  start_heading_deg: -162.2
  goal: [13.18, 5.28]
- id: test-001/017
  start: [13.53, 6.28]
  start_heading_deg: -81.8
  goal: [0.98, 9.03]
- id: test-001/018
  start: [1.28, 1.07]
  start_heading_deg: -54.6
  goal: [4.42, 6.68]
- id: test-001/019
  start: [13.98, 1.88]
  start_heading_deg: -16.0
  goal: [4.08, 0.38]
