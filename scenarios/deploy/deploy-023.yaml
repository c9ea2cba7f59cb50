# generated: askhelp scenarios generate --style val --seed 404 (scene 23)
format: askhelp-scenario/1
name: deploy-023
split: deploy
scene:
  size: [15.3, 12.1]
  wall_height: 2.6
  wall_thickness: 0.15
  floor_color: '#d2cfc6'
  wall_color: '#8fa6b2'
  ceiling_color: '#e9eef2'
  floor_texture: {kind: checker, color2: '#9d9b94', scale: 1.0}
  wall_texture: {kind: checker, color2: '#6b7c85', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [15.3, 0.0]
  - - [7.49, 2.45]
    - [10.11, 2.45]
  - - [10.99, 2.45]
    - [12.22, 2.45]
  - - [0.0, 3.18]
    - [1.13, 3.18]
  - - [1.96, 3.18]
    - [7.49, 3.18]
  - - [12.22, 3.43]
    - [12.72, 3.43]
  - - [13.68, 3.43]
    - [15.3, 3.43]
  - - [7.49, 3.57]
    - [8.78, 3.57]
  - - [9.69, 3.57]
    - [12.22, 3.57]
  - - [7.49, 6.01]
    - [15.3, 6.01]
  - - [0.0, 7.88]
    - [5.84, 7.88]
  - - [6.65, 7.88]
    - [7.49, 7.88]
  - - [7.49, 8.45]
    - [7.83, 8.45]
  - - [8.72, 8.45]
    - [11.55, 8.45]
  - - [11.55, 8.92]
    - [15.3, 8.92]
  - - [0.0, 9.27]
    - [1.21, 9.27]
  - - [2.08, 9.27]
    - [5.69, 9.27]
  - - [6.59, 9.27]
    - [7.49, 9.27]
  - - [7.49, 9.65]
    - [9.56, 9.65]
  - - [10.51, 9.65]
    - [11.55, 9.65]
  - - [0.0, 12.1]
    - [15.3, 12.1]
  - - [0.0, 0.0]
    - [0.0, 12.1]
  - - [2.45, 3.18]
    - [2.45, 6.44]
  - - [2.45, 7.33]
    - [2.45, 7.88]
  - - [2.92, 0.0]
    - [2.92, 0.61]
  - - [2.92, 1.46]
    - [2.92, 3.18]
  - - [3.72, 3.18]
    - [3.72, 5.51]
  - - [3.72, 6.43]
    - [3.72, 7.88]
  - - [3.8, 9.27]
    - [3.8, 12.1]
  - - [4.23, 0.0]
    - [4.23, 0.82]
  - - [4.23, 1.77]
    - [4.23, 3.18]
  - - [5.08, 9.27]
    - [5.08, 10.31]
  - - [5.08, 11.25]
    - [5.08, 12.1]
  - - [7.49, 0.0]
    - [7.49, 0.43]
  - - [7.49, 1.33]
    - [7.49, 4.82]
  - - [7.49, 5.64]
    - [7.49, 6.5]
  - - [7.49, 7.45]
    - [7.49, 12.1]
  - - [11.55, 6.01]
    - [11.55, 6.63]
  - - [11.55, 7.48]
    - [11.55, 10.16]
  - - [11.55, 11.02]
    - [11.55, 12.1]
  - - [12.22, 0.0]
    - [12.22, 0.7]
  - - [12.22, 1.59]
    - [12.22, 6.01]
  - - [15.3, 0.0]
    - [15.3, 12.1]
  obstacles:
  - shape: cylinder
    center: [13.26, 10.87]
    radius: 0.22
    height: 1.09
    color: '#16a085'
  - shape: box
    center: [13.05, 9.58]
    size: [0.52, 0.47, 0.99]
    yaw_deg: 170.8
    color: '#2e4a62'
  - shape: box
    center: [14.56, 10.86]
    size: [1.98, 1.27, 0.65]
    yaw_deg: 89.1
    color: '#27ae60'
  - shape: box
    center: [14.75, 7.41]
    size: [2.07, 0.9, 0.85]
    yaw_deg: 91.5
    color: '#c0392b'
  - shape: cylinder
    center: [13.45, 8.23]
    radius: 0.22
    height: 0.65
    color: '#27ae60'
  - shape: box
    center: [8.3, 10.8]
    size: [1.9, 1.41, 0.5]
    yaw_deg: 87.7
    color: '#16a085'
  - shape: box
    center: [9.32, 6.81]
    size: [0.46, 0.45, 0.86]
    yaw_deg: 160.2
    color: '#c0392b'
  - shape: box
    center: [13.35, 4.71]
    size: [1.6, 0.61, 0.77]
    yaw_deg: 170.6
    color: '#c0392b'
  - shape: cylinder
    center: [14.35, 5.57]
    radius: 0.16
    height: 0.69
    color: '#8e44ad'
  - shape: cylinder
    center: [11.43, 3.96]
    radius: 0.24
    height: 0.6
    color: '#ecf0f1'
  - shape: box
    center: [11.36, 5.16]
    size: [0.54, 0.48, 0.88]
    yaw_deg: 115.0
    color: '#34495e'
  - shape: box
    center: [10.44, 1.31]
    size: [0.52, 0.51, 0.95]
    yaw_deg: 106.4
    color: '#c0392b'
  - shape: cylinder
    center: [7.1, 8.94]
    radius: 0.18
    height: 0.6
    color: '#34495e'
  - shape: box
    center: [6.23, 11.54]
    size: [0.48, 0.46, 0.92]
    yaw_deg: 126.1
    color: '#c0392b'
  - shape: box
    center: [1.07, 10.86]
    size: [1.42, 0.93, 0.77]
    yaw_deg: 157.0
    color: '#27ae60'
  - shape: box
    center: [3.13, 10.69]
    size: [1.95, 1.13, 0.57]
    yaw_deg: 91.3
    color: '#f1c40f'
  - shape: cylinder
    center: [5.7, 4.52]
    radius: 0.17
    height: 0.48
    color: '#16a085'
  - shape: cylinder
    center: [5.52, 6.34]
    radius: 0.17
    height: 1.26
    color: '#8e44ad'
  - shape: box
    center: [6.28, 3.45]
    size: [1.73, 0.32, 1.6]
    yaw_deg: 2.1
    color: '#8e44ad'
  - shape: cylinder
    center: [4.37, 4.52]
    radius: 0.21
    height: 0.52
    color: '#2e4a62'
  - shape: cylinder
    center: [4.88, 5.62]
    radius: 0.16
    height: 0.5
    color: '#27ae60'
  - shape: box
    center: [1.01, 4.9]
    size: [0.84, 0.63, 0.73]
    yaw_deg: 119.9
    color: '#34495e'
  - shape: box
    center: [5.58, 1.73]
    size: [0.87, 0.82, 0.75]
    yaw_deg: 91.0
    color: '#34495e'
  - shape: cylinder
    center: [6.73, 2.08]
    radius: 0.23
    height: 0.41
    color: '#34495e'
episodes:
- id: deploy-023/000
  start: [8.62, 4.28]
  start_heading_deg: -172.1
  goal: [12.28, 10.43]
- id: deploy-023/001
  start: [2.68, 8.83]
  start_heading_deg: -74.5
  goal: [1.78, 6.78]
- id: deploy-023/002
  start: [4.67, 1.83]
  start_heading_deg: -149.1
  goal: [8.47, 8.97]
- id: deploy-023/003
  start: [2.02, 9.83]
  start_heading_deg: -107.0
  goal: [11.38, 1.43]
- id: deploy-023/004
  start: [4.73, 8.68]
  start_heading_deg: -16.3
  goal: [8.33, 5.18]
- id: deploy-023/005
  start: [14.28, 2.68]
  start_heading_deg: 30.3
  goal: [6.28, 6.38]
- id: deploy-023/006
  start: [4.73, 7.23]
  start_heading_deg: 27.7
  goal: [3.68, 2.68]
- id: deploy-023/007
  start: [2.73, 0.93]
  start_heading_deg: -96.8
  goal: [9.58, 5.33]
- id: deploy-023/008
  start: [1.83, 11.68]
  start_heading_deg: -139.6
  goal: [4.12, 11.53]
- id: deploy-023/009
  start: [2.08, 2.53]
  start_heading_deg: -47.3
  goal: [12.93, 6.58]
- id: deploy-023/010
  start: [11.68, 5.68]
  start_heading_deg: 25.8
  goal: [6.12, 0.73]
- id: deploy-023/011
  start: [10.08, 4.93]
  start_heading_deg: -122.5
  goal: [13.68, 0.68]
- id: deploy-023/012
  start: [12.03, 11.18]
  start_heading_deg: -98.8
  goal: [1.38, 1.83]
- id: deploy-023/013
  start: [0.58, 9.68]
  start_heading_deg: 3.6
  goal: [3.38, 6.18]
- id: deploy-023/014
  start: [1.68, 9.38]
  start_heading_deg: 66.7
  goal: [12.78, 2.43]
- id: deploy-023/015
  start: [6.28, 2.68]
  start_heading_deg: 131.1
  goal: [6.12, 9.28]
- id: deploy-023/016
  start: [8.88, 0.62]
  start_heading_deg: -131.0
  goal: [0.38, 6.23]
- id: deploy-023/017
  start: [2.02, 4.83]
  start_heading_deg: 86.7
  goal: [4.67, 6.73]
- id: deploy-023/018
  start: [12.78, 7.73]
  start_heading_deg: -175.5
  goal: [8.18, 1.53]
- id: deploy-023/019
  start: [8.28, 3.23]
  start_heading_deg: -167.3
  goal: [6.03, 4.93]
- id: deploy-023/020
  start: [1.93, 3.53]
  start_heading_deg: -18.8
  goal: [4.12, 5.43]
- id: deploy-023/021
  start: [6.68, 10.43]
  start_heading_deg: 178.3
  goal: [13.03, 1.58]
- id: deploy-023/022
  start: [14.08, 6.88]
  start_heading_deg: 88.5
  goal: [9.73, 9.33]
- id: deploy-023/023
  start: [6.93, 11.03]
  start_heading_deg: -51.2
  goal: [14.78, 2.48]
- id: deploy-023/024
  start: [0.48, 8.22]
  start_heading_deg: -107.5
  goal: [10.12, 5.38]
