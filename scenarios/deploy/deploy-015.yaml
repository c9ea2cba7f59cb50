# generated: askhelp scenarios generate --style val --seed 404 (scene 15)
format: askhelp-scenario/1
name: deploy-015
split: deploy
scene:
  size: [16.7, 9.9]
  wall_height: 2.6
  wall_thickness: 0.15
  floor_color: '#7f8c8d'
  wall_color: '#b7cbbf'
  ceiling_color: '#fafafa'
  floor_texture: {kind: tiles, color2: '#5f6969', scale: 1.0}
  wall_texture: {kind: stripes, color2: '#89988f', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [16.7, 0.0]
  - - [12.95, 2.78]
    - [14.53, 2.78]
  - - [15.41, 2.78]
    - [16.7, 2.78]
  - - [2.6, 3.02]
    - [5.67, 3.02]
  - - [0.0, 3.2]
    - [0.93, 3.2]
  - - [1.81, 3.2]
    - [2.6, 3.2]
  - - [5.67, 4.04]
    - [12.95, 4.04]
  - - [0.0, 6.12]
    - [0.38, 6.12]
  - - [2.04, 6.12]
    - [3.76, 6.12]
  - - [4.75, 6.12]
    - [5.67, 6.12]
  - - [5.67, 6.54]
    - [9.52, 6.54]
  - - [12.95, 6.7]
    - [15.1, 6.7]
  - - [16.01, 6.7]
    - [16.7, 6.7]
  - - [9.52, 7.48]
    - [12.95, 7.48]
  - - [0.0, 9.9]
    - [16.7, 9.9]
  - - [0.0, 0.0]
    - [0.0, 9.9]
  - - [2.6, 0.0]
    - [2.6, 1.79]
  - - [2.6, 2.72]
    - [2.6, 3.91]
  - - [2.6, 4.88]
    - [2.6, 6.12]
  - - [2.83, 6.12]
    - [2.83, 9.9]
  - - [5.67, 0.0]
    - [5.67, 0.82]
  - - [5.67, 1.68]
    - [5.67, 9.9]
  - - [8.89, 0.0]
    - [8.89, 0.96]
  - - [8.89, 1.86]
    - [8.89, 4.04]
  - - [9.52, 4.04]
    - [9.52, 4.61]
  - - [9.52, 5.53]
    - [9.52, 8.62]
  - - [9.52, 9.56]
    - [9.52, 9.9]
  - - [10.06, 0.0]
    - [10.06, 2.57]
  - - [10.06, 3.49]
    - [10.06, 4.04]
  - - [12.95, 0.0]
    - [12.95, 1.18]
  - - [12.95, 2.1]
    - [12.95, 5.36]
  - - [12.95, 6.35]
    - [12.95, 8.06]
  - - [12.95, 9.01]
    - [12.95, 9.9]
  - - [16.7, 0.0]
    - [16.7, 9.9]
  obstacles:
  - shape: box
    center: [15.11, 9.63]
    size: [1.72, 0.33, 1.41]
    yaw_deg: 2.7
    color: '#27ae60'
  - shape: cylinder
    center: [16.09, 8.03]
    radius: 0.16
    height: 0.62
    color: '#ecf0f1'
  - shape: box
    center: [13.98, 3.89]
    size: [0.51, 0.49, 0.96]
    yaw_deg: 57.8
    color: '#27ae60'
  - shape: box
    center: [14.07, 6.37]
    size: [0.65, 0.45, 0.99]
    yaw_deg: 1.3
    color: '#16a085'
  - shape: box
    center: [14.62, 1.15]
    size: [1.15, 0.88, 0.77]
    yaw_deg: 139.7
    color: '#c0392b'
  - shape: cylinder
    center: [16.22, 2.39]
    radius: 0.19
    height: 0.48
    color: '#c0392b'
  - shape: cylinder
    center: [13.94, 2.44]
    radius: 0.16
    height: 0.44
    color: '#8e44ad'
  - shape: box
    center: [11.63, 9.28]
    size: [0.52, 0.49, 0.89]
    yaw_deg: 154.5
    color: '#34495e'
  - shape: box
    center: [10.48, 8.4]
    size: [0.46, 0.51, 0.93]
    yaw_deg: 121.5
    color: '#f1c40f'
  - shape: box
    center: [9.92, 6.27]
    size: [0.79, 0.59, 1.06]
    yaw_deg: 91.9
    color: '#16a085'
  - shape: cylinder
    center: [11.06, 6.77]
    radius: 0.17
    height: 0.63
    color: '#2e4a62'
  - shape: cylinder
    center: [11.55, 4.94]
    radius: 0.22
    height: 0.53
    color: '#27ae60'
  - shape: box
    center: [6.3, 6.88]
    size: [0.9, 0.46, 1.28]
    yaw_deg: -0.4
    color: '#ecf0f1'
  - shape: box
    center: [8.0, 7.37]
    size: [1.03, 0.67, 0.74]
    yaw_deg: 25.0
    color: '#8e44ad'
  - shape: cylinder
    center: [7.94, 9.1]
    radius: 0.17
    height: 0.69
    color: '#ecf0f1'
  - shape: box
    center: [10.33, 1.27]
    size: [1.02, 0.34, 1.23]
    yaw_deg: 87.9
    color: '#c0392b'
  - shape: box
    center: [11.28, 2.32]
    size: [0.47, 0.49, 1.0]
    yaw_deg: 124.7
    color: '#16a085'
  - shape: box
    center: [12.04, 0.34]
    size: [1.15, 0.46, 1.32]
    yaw_deg: 1.7
    color: '#16a085'
  - shape: cylinder
    center: [8.1, 0.69]
    radius: 0.23
    height: 0.6
    color: '#c0392b'
  - shape: box
    center: [8.07, 3.73]
    size: [1.36, 0.42, 1.61]
    yaw_deg: 2.0
    color: '#16a085'
  - shape: box
    center: [6.73, 0.98]
    size: [0.49, 0.46, 0.86]
    yaw_deg: 87.4
    color: '#ecf0f1'
  - shape: box
    center: [7.49, 2.17]
    size: [0.49, 0.49, 0.93]
    yaw_deg: 139.0
    color: '#16a085'
  - shape: box
    center: [4.9, 8.71]
    size: [1.95, 1.33, 0.62]
    yaw_deg: 88.4
    color: '#16a085'
  - shape: box
    center: [0.4, 7.48]
    size: [1.01, 0.59, 0.99]
    yaw_deg: 87.7
    color: '#8e44ad'
  - shape: cylinder
    center: [3.55, 5.11]
    radius: 0.17
    height: 1.2
    color: '#27ae60'
  - shape: box
    center: [3.73, 1.56]
    size: [0.54, 0.55, 1.0]
    yaw_deg: 145.5
    color: '#c0392b'
  - shape: box
    center: [1.19, 4.9]
    size: [0.51, 0.54, 0.94]
    yaw_deg: 73.7
    color: '#16a085'
  - shape: box
    center: [0.34, 2.29]
    size: [1.05, 0.48, 1.28]
    yaw_deg: 88.4
    color: '#8e44ad'
  - shape: cylinder
    center: [1.39, 1.77]
    radius: 0.28
    height: 1.22
    color: '#2e4a62'
  - shape: cylinder
    center: [0.55, 0.8]
    radius: 0.21
    height: 0.49
    color: '#8e44ad'
  - shape: cylinder
    center: [1.59, 0.47]
    radius: 0.29
    height: 0.69
    color: '#27ae60'
episodes:
- id: deploy-015/000
  start: [15.03, 4.08]
  start_heading_deg: 28.3
  goal: [3.78, 4.53]
- id: deploy-015/001
  start: [9.58, 3.18]
  start_heading_deg: 143.3
  goal: [0.88, 8.28]
- id: deploy-015/002
  start: [0.33, 1.43]
  start_heading_deg: 90.1
  goal: [3.48, 3.53]
- id: deploy-015/003
  start: [6.23, 3.12]
  start_heading_deg: 29.3
  goal: [0.43, 4.42]
- id: deploy-015/004
  start: [15.83, 1.33]
  start_heading_deg: 40.4
  goal: [6.93, 8.43]
- id: deploy-015/005
  start: [12.08, 0.98]
  start_heading_deg: 60.1
  goal: [2.38, 6.83]
- id: deploy-015/006
  start: [4.88, 2.12]
  start_heading_deg: 0.2
  goal: [13.33, 8.38]
- id: deploy-015/007
  start: [3.12, 4.58]
  start_heading_deg: 172.4
  goal: [13.28, 3.88]
- id: deploy-015/008
  start: [10.93, 3.03]
  start_heading_deg: 102.5
  goal: [12.98, 5.93]
- id: deploy-015/009
  start: [3.62, 6.98]
  start_heading_deg: 25.1
  goal: [11.78, 3.48]
- id: deploy-015/010
  start: [8.88, 6.88]
  start_heading_deg: 93.2
  goal: [8.68, 5.58]
- id: deploy-015/011
  start: [15.53, 8.62]
  start_heading_deg: -163.9
  goal: [10.73, 6.03]
- id: deploy-015/012
  start: [4.93, 2.33]
  start_heading_deg: -74.9
  goal: [3.03, 4.53]
- id: deploy-015/013
  start: [3.58, 0.58]
  start_heading_deg: 171.0
  goal: [3.03, 5.62]
- id: deploy-015/014
  start: [15.33, 8.18]
  start_heading_deg: 137.2
  goal: [10.58, 6.18]
- id: deploy-015/015
  start: [16.38, 9.47]
  start_heading_deg: 30.6
  goal: [12.12, 3.18]
- id: deploy-015/016
  start: [9.38, 3.68]
  start_heading_deg: 73.4
  goal: [4.62, 3.68]
- id: deploy-015/017
  start: [4.33, 1.48]
  start_heading_deg: -9.2
  goal: [3.62, 3.48]
- id: deploy-015/018
  start: [13.93, 7.33]
  start_heading_deg: 48.6
  goal: [15.78, 3.18]
- id: deploy-015/019
  start: [14.93, 2.93]
  start_heading_deg: 163.0
  goal: [0.53, 4.38]
- id: deploy-015/020
  start: [7.93, 2.78]
  start_heading_deg: -58.2
  goal: [14.73, 3.73]
- id: deploy-015/021
  start: [16.32, 8.58]
  start_heading_deg: 93.9
  goal: [6.83, 6.03]
- id: deploy-015/022
  start: [1.73, 5.53]
  start_heading_deg: 144.8
  goal: [3.33, 8.58]
- id: deploy-015/023
  start: [8.72, 8.03]
  start_heading_deg: -39.0
  goal: [14.23, 8.03]
- id: deploy-015/024
  start: [15.98, 5.73]
  start_heading_deg: -81.3
  goal: [7.58, 8.12]
