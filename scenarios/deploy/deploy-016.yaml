# generated: askhelp scenarios generate --style val --seed 404 (scene 16)
format: askhelp-scenario/1
name: deploy-016
split: deploy
scene:
  size: [14.3, 11.3]
  wall_height: 2.6
  wall_thickness: 0.15
  floor_color: '#7f8c8d'
  wall_color: '#c4ccd6'
  ceiling_color: '#fafafa'
  floor_texture: {kind: checker, color2: '#5f6969', scale: 1.0}
  wall_texture: {kind: stripes, color2: '#9399a0', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [14.3, 0.0]
  - - [5.0, 2.78]
    - [8.6, 2.78]
  - - [8.6, 3.0]
    - [8.9, 3.0]
  - - [11.4, 3.0]
    - [11.79, 3.0]
  - - [0.0, 3.07]
    - [1.14, 3.07]
  - - [2.12, 3.07]
    - [2.55, 3.07]
  - - [2.55, 3.17]
    - [3.21, 3.17]
  - - [4.04, 3.17]
    - [5.0, 3.17]
  - - [11.79, 4.73]
    - [12.55, 4.73]
  - - [13.51, 4.73]
    - [14.3, 4.73]
  - - [5.0, 5.42]
    - [5.49, 5.42]
  - - [6.46, 5.42]
    - [9.21, 5.42]
  - - [10.06, 5.42]
    - [11.79, 5.42]
  - - [0.0, 5.58]
    - [1.0, 5.58]
  - - [1.83, 5.58]
    - [3.6, 5.58]
  - - [4.48, 5.58]
    - [5.0, 5.58]
  - - [11.79, 6.02]
    - [13.01, 6.02]
  - - [13.84, 6.02]
    - [14.3, 6.02]
  - - [5.0, 6.52]
    - [5.55, 6.52]
  - - [7.29, 6.52]
    - [10.07, 6.52]
  - - [11.05, 6.52]
    - [11.79, 6.52]
  - - [0.0, 8.17]
    - [2.75, 8.17]
  - - [3.69, 8.17]
    - [5.0, 8.17]
  - - [11.79, 8.88]
    - [14.3, 8.88]
  - - [0.0, 11.3]
    - [14.3, 11.3]
  - - [0.0, 0.0]
    - [0.0, 11.3]
  - - [2.41, 8.17]
    - [2.41, 9.83]
  - - [2.41, 10.75]
    - [2.41, 11.3]
  - - [2.55, 0.0]
    - [2.55, 5.58]
  - - [5.0, 0.0]
    - [5.0, 0.72]
  - - [5.0, 1.54]
    - [5.0, 4.07]
  - - [5.0, 4.92]
    - [5.0, 8.91]
  - - [5.0, 9.72]
    - [5.0, 11.3]
  - - [7.9, 6.52]
    - [7.9, 11.3]
  - - [8.6, 0.0]
    - [8.6, 0.55]
  - - [8.6, 1.44]
    - [8.6, 5.42]
  - - [11.79, 0.0]
    - [11.79, 7.04]
  - - [11.79, 7.89]
    - [11.79, 9.73]
  - - [11.79, 10.63]
    - [11.79, 11.3]
  - - [14.3, 0.0]
    - [14.3, 11.3]
  obstacles:
  - shape: cylinder
    center: [13.71, 7.1]
    radius: 0.19
    height: 0.5
    color: '#34495e'
  - shape: cylinder
    center: [13.38, 7.93]
    radius: 0.15
    height: 0.6
    color: '#c0392b'
  - shape: cylinder
    center: [13.29, 3.32]
    radius: 0.16
    height: 1.04
    color: '#8e44ad'
  - shape: box
    center: [13.53, 0.29]
    size: [1.26, 0.38, 1.65]
    yaw_deg: 0.4
    color: '#c0392b'
  - shape: cylinder
    center: [13.78, 1.36]
    radius: 0.21
    height: 0.9
    color: '#34495e'
  - shape: box
    center: [9.77, 11.04]
    size: [1.24, 0.31, 1.76]
    yaw_deg: -0.4
    color: '#ecf0f1'
  - shape: box
    center: [7.38, 9.68]
    size: [0.48, 0.5, 0.95]
    yaw_deg: 73.2
    color: '#27ae60'
  - shape: box
    center: [11.49, 1.34]
    size: [1.39, 0.39, 1.89]
    yaw_deg: 91.8
    color: '#c0392b'
  - shape: cylinder
    center: [9.85, 0.77]
    radius: 0.22
    height: 0.66
    color: '#16a085'
  - shape: box
    center: [7.15, 4.01]
    size: [0.54, 0.47, 1.0]
    yaw_deg: 71.5
    color: '#8e44ad'
  - shape: cylinder
    center: [7.08, 5.1]
    radius: 0.16
    height: 1.08
    color: '#27ae60'
  - shape: box
    center: [8.31, 4.31]
    size: [1.12, 0.37, 1.57]
    yaw_deg: 88.5
    color: '#ecf0f1'
  - shape: box
    center: [6.74, 1.8]
    size: [0.49, 0.54, 0.86]
    yaw_deg: 38.1
    color: '#27ae60'
  - shape: box
    center: [7.39, 0.35]
    size: [0.75, 0.5, 1.01]
    yaw_deg: 0.2
    color: '#ecf0f1'
  - shape: box
    center: [5.48, 2.43]
    size: [0.64, 0.49, 1.06]
    yaw_deg: -1.6
    color: '#ecf0f1'
  - shape: cylinder
    center: [3.85, 10.86]
    radius: 0.21
    height: 0.97
    color: '#f1c40f'
  - shape: box
    center: [1.19, 8.74]
    size: [2.07, 0.92, 0.78]
    yaw_deg: -1.3
    color: '#34495e'
  - shape: box
    center: [1.33, 10.43]
    size: [0.49, 0.45, 0.96]
    yaw_deg: 178.1
    color: '#2e4a62'
  - shape: box
    center: [4.68, 7.07]
    size: [1.35, 0.42, 1.41]
    yaw_deg: 92.2
    color: '#ecf0f1'
  - shape: cylinder
    center: [2.08, 7.04]
    radius: 0.19
    height: 1.17
    color: '#c0392b'
  - shape: cylinder
    center: [1.2, 6.61]
    radius: 0.19
    height: 1.25
    color: '#16a085'
  - shape: box
    center: [3.02, 6.5]
    size: [1.2, 0.66, 0.76]
    yaw_deg: 78.2
    color: '#2e4a62'
  - shape: box
    center: [0.28, 6.95]
    size: [1.27, 0.34, 1.35]
    yaw_deg: 89.8
    color: '#ecf0f1'
  - shape: box
    center: [3.38, 1.55]
    size: [1.08, 0.84, 0.75]
    yaw_deg: 91.5
    color: '#c0392b'
  - shape: box
    center: [3.44, 0.28]
    size: [1.51, 0.35, 1.82]
    yaw_deg: -0.9
    color: '#c0392b'
  - shape: box
    center: [0.3, 4.29]
    size: [1.62, 0.4, 1.69]
    yaw_deg: 87.3
    color: '#27ae60'
episodes:
- id: deploy-016/000
  start: [5.53, 1.53]
  start_heading_deg: 48.6
  goal: [2.23, 1.83]
- id: deploy-016/001
  start: [10.73, 4.53]
  start_heading_deg: 84.4
  goal: [13.98, 10.08]
- id: deploy-016/002
  start: [8.22, 1.03]
  start_heading_deg: 40.7
  goal: [3.03, 10.03]
- id: deploy-016/003
  start: [7.78, 3.23]
  start_heading_deg: -67.3
  goal: [6.98, 8.43]
- id: deploy-016/004
  start: [8.78, 7.12]
  start_heading_deg: 67.7
  goal: [6.18, 10.68]
- id: deploy-016/005
  start: [10.48, 2.98]
  start_heading_deg: 82.1
  goal: [0.53, 10.48]
- id: deploy-016/006
  start: [10.28, 1.62]
  start_heading_deg: -177.5
  goal: [12.93, 4.42]
- id: deploy-016/007
  start: [8.72, 10.83]
  start_heading_deg: -80.0
  goal: [12.73, 8.47]
- id: deploy-016/008
  start: [13.38, 10.28]
  start_heading_deg: -74.5
  goal: [10.83, 3.53]
- id: deploy-016/009
  start: [9.33, 6.98]
  start_heading_deg: -119.7
  goal: [7.48, 1.93]
- id: deploy-016/010
  start: [13.98, 10.78]
  start_heading_deg: -125.3
  goal: [3.93, 3.73]
- id: deploy-016/011
  start: [8.93, 4.17]
  start_heading_deg: 13.9
  goal: [0.73, 7.83]
- id: deploy-016/012
  start: [3.33, 10.53]
  start_heading_deg: 46.8
  goal: [10.48, 8.97]
- id: deploy-016/013
  start: [7.58, 7.38]
  start_heading_deg: -169.1
  goal: [12.33, 9.43]
- id: deploy-016/014
  start: [5.83, 1.78]
  start_heading_deg: -126.8
  goal: [6.18, 6.18]
- id: deploy-016/015
  start: [0.73, 7.83]
  start_heading_deg: 104.5
  goal: [4.53, 1.62]
- id: deploy-016/016
  start: [12.68, 0.88]
  start_heading_deg: 65.4
  goal: [6.03, 3.78]
- id: deploy-016/017
  start: [0.88, 4.62]
  start_heading_deg: 46.7
  goal: [10.98, 1.93]
- id: deploy-016/018
  start: [3.23, 4.48]
  start_heading_deg: 22.6
  goal: [11.48, 2.68]
- id: deploy-016/019
  start: [1.18, 1.12]
  start_heading_deg: -97.5
  goal: [9.58, 5.68]
- id: deploy-016/020
  start: [6.33, 2.38]
  start_heading_deg: -52.3
  goal: [4.08, 4.48]
- id: deploy-016/021
  start: [10.43, 5.83]
  start_heading_deg: 83.8
  goal: [12.28, 5.53]
- id: deploy-016/022
  start: [11.28, 2.58]
  start_heading_deg: 90.8
  goal: [0.38, 1.23]
- id: deploy-016/023
  start: [5.88, 7.43]
  start_heading_deg: -104.9
  goal: [8.12, 0.98]
- id: deploy-016/024
  start: [10.83, 10.73]
  start_heading_deg: -19.3
  goal: [2.73, 9.68]
