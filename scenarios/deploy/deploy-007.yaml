# generated: askhelp scenarios generate --style val --seed 404 (scene 7)
format: askhelp-scenario/1
name: deploy-007
split: deploy
scene:
  size: [13.7, 12.5]
  wall_height: 2.6
  wall_thickness: 0.15
  floor_color: '#7f8c8d'
  wall_color: '#c4ccd6'
  ceiling_color: '#e9eef2'
  floor_texture: {kind: tiles, color2: '#5f6969', scale: 1.0}
  wall_texture: {kind: checker, color2: '#9399a0', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [13.7, 0.0]
  - - [4.78, 2.5]
    - [8.4, 2.5]
  - - [9.71, 2.65]
    - [13.7, 2.65]
  - - [0.0, 4.2]
    - [3.62, 4.2]
  - - [4.78, 5.48]
    - [6.87, 5.48]
  - - [7.74, 5.48]
    - [11.51, 5.48]
  - - [12.43, 5.48]
    - [13.7, 5.48]
  - - [4.78, 6.73]
    - [8.38, 6.73]
  - - [9.3, 6.73]
    - [11.17, 6.73]
  - - [13.23, 6.73]
    - [13.7, 6.73]
  - - [0.0, 7.37]
    - [0.59, 7.37]
  - - [1.51, 7.37]
    - [3.62, 7.37]
  - - [0.0, 8.61]
    - [0.95, 8.61]
  - - [1.9, 8.61]
    - [3.62, 8.61]
  - - [10.55, 9.41]
    - [11.11, 9.41]
  - - [11.96, 9.41]
    - [13.7, 9.41]
  - - [7.27, 9.72]
    - [8.12, 9.72]
  - - [9.1, 9.72]
    - [10.55, 9.72]
  - - [4.78, 9.95]
    - [7.27, 9.95]
  - - [0.0, 12.5]
    - [13.7, 12.5]
  - - [0.0, 0.0]
    - [0.0, 12.5]
  - - [3.62, 0.0]
    - [3.62, 2.05]
  - - [3.62, 3.01]
    - [3.62, 5.41]
  - - [3.62, 6.41]
    - [3.62, 9.45]
  - - [3.62, 10.37]
    - [3.62, 12.5]
  - - [4.78, 0.0]
    - [4.78, 1.17]
  - - [4.78, 2.1]
    - [4.78, 7.17]
  - - [4.78, 9.16]
    - [4.78, 10.33]
  - - [4.78, 11.33]
    - [4.78, 12.5]
  - - [7.27, 6.73]
    - [7.27, 7.31]
  - - [7.27, 8.29]
    - [7.27, 12.5]
  - - [8.4, 0.0]
    - [8.4, 0.63]
  - - [8.4, 1.59]
    - [8.4, 5.48]
  - - [9.71, 0.0]
    - [9.71, 1.31]
  - - [9.71, 2.15]
    - [9.71, 3.23]
  - - [9.71, 4.06]
    - [9.71, 5.48]
  - - [10.55, 6.73]
    - [10.55, 7.77]
  - - [10.55, 8.68]
    - [10.55, 12.5]
  - - [13.7, 0.0]
    - [13.7, 12.5]
  obstacles:
  - shape: cylinder
    center: [5.39, 6.16]
    radius: 0.23
    height: 0.63
    color: '#f1c40f'
  - shape: box
    center: [13.4, 11.27]
    size: [0.97, 0.38, 1.97]
    yaw_deg: 91.9
    color: '#2e4a62'
  - shape: cylinder
    center: [11.76, 10.82]
    radius: 0.21
    height: 0.55
    color: '#27ae60'
  - shape: cylinder
    center: [12.95, 9.75]
    radius: 0.23
    height: 0.6
    color: '#34495e'
  - shape: box
    center: [7.68, 11.11]
    size: [0.73, 0.6, 0.93]
    yaw_deg: 88.3
    color: '#2e4a62'
  - shape: box
    center: [9.84, 9.35]
    size: [0.74, 0.53, 1.25]
    yaw_deg: 0.3
    color: '#f1c40f'
  - shape: box
    center: [8.66, 8.5]
    size: [0.47, 0.47, 0.89]
    yaw_deg: 156.8
    color: '#f1c40f'
  - shape: cylinder
    center: [5.86, 11.89]
    radius: 0.24
    height: 0.57
    color: '#34495e'
  - shape: box
    center: [5.9, 7.5]
    size: [0.55, 0.5, 0.99]
    yaw_deg: 56.9
    color: '#8e44ad'
  - shape: cylinder
    center: [5.13, 9.2]
    radius: 0.2
    height: 1.24
    color: '#27ae60'
  - shape: cylinder
    center: [6.25, 9.34]
    radius: 0.16
    height: 0.97
    color: '#8e44ad'
  - shape: box
    center: [10.92, 3.22]
    size: [0.53, 0.46, 0.94]
    yaw_deg: 72.4
    color: '#ecf0f1'
  - shape: box
    center: [12.39, 2.38]
    size: [1.05, 0.32, 1.99]
    yaw_deg: 1.9
    color: '#34495e'
  - shape: box
    center: [6.01, 3.69]
    size: [1.44, 0.96, 0.73]
    yaw_deg: 86.4
    color: '#27ae60'
  - shape: box
    center: [7.15, 0.34]
    size: [0.8, 0.48, 1.19]
    yaw_deg: -0.6
    color: '#8e44ad'
  - shape: cylinder
    center: [0.43, 9.59]
    radius: 0.25
    height: 0.93
    color: '#16a085'
  - shape: box
    center: [1.37, 10.86]
    size: [1.5, 0.8, 0.77]
    yaw_deg: 110.4
    color: '#27ae60'
  - shape: box
    center: [0.69, 3.08]
    size: [0.5, 0.55, 0.96]
    yaw_deg: 86.6
    color: '#f1c40f'
  - shape: box
    center: [2.23, 1.52]
    size: [1.08, 0.88, 0.75]
    yaw_deg: 142.0
    color: '#2e4a62'
  - shape: box
    center: [0.78, 0.32]
    size: [1.23, 0.43, 1.9]
    yaw_deg: 1.9
    color: '#f1c40f'
  - shape: box
    center: [2.49, 3.94]
    size: [1.73, 0.3, 1.79]
    yaw_deg: 2.5
    color: '#27ae60'
episodes:
- id: deploy-007/000
  start: [9.33, 4.67]
  start_heading_deg: 108.2
  goal: [2.58, 2.33]
- id: deploy-007/001
  start: [7.62, 3.73]
  start_heading_deg: 60.6
  goal: [9.68, 7.08]
- id: deploy-007/002
  start: [12.78, 3.08]
  start_heading_deg: -122.0
  goal: [7.53, 4.98]
- id: deploy-007/003
  start: [3.03, 5.48]
  start_heading_deg: -6.4
  goal: [0.33, 1.03]
- id: deploy-007/004
  start: [11.08, 3.78]
  start_heading_deg: 31.3
  goal: [10.23, 10.33]
- id: deploy-007/005
  start: [2.02, 2.43]
  start_heading_deg: 171.8
  goal: [5.12, 0.78]
- id: deploy-007/006
  start: [5.62, 10.48]
  start_heading_deg: -33.0
  goal: [4.23, 3.08]
- id: deploy-007/007
  start: [11.73, 0.38]
  start_heading_deg: 104.7
  goal: [13.03, 7.28]
- id: deploy-007/008
  start: [7.62, 9.03]
  start_heading_deg: 53.0
  goal: [2.33, 11.73]
- id: deploy-007/009
  start: [7.93, 0.48]
  start_heading_deg: -95.0
  goal: [1.07, 1.33]
- id: deploy-007/010
  start: [9.33, 4.03]
  start_heading_deg: 5.4
  goal: [1.12, 1.38]
- id: deploy-007/011
  start: [8.88, 0.58]
  start_heading_deg: 20.6
  goal: [4.42, 3.23]
- id: deploy-007/012
  start: [10.03, 11.08]
  start_heading_deg: 124.1
  goal: [11.23, 10.88]
- id: deploy-007/013
  start: [7.23, 6.38]
  start_heading_deg: 21.2
  goal: [2.23, 10.38]
- id: deploy-007/014
  start: [4.33, 4.33]
  start_heading_deg: 63.0
  goal: [8.33, 11.58]
- id: deploy-007/015
  start: [6.68, 9.38]
  start_heading_deg: 132.2
  goal: [3.03, 12.12]
- id: deploy-007/016
  start: [0.73, 1.83]
  start_heading_deg: -100.5
  goal: [12.93, 7.53]
- id: deploy-007/017
  start: [5.73, 9.33]
  start_heading_deg: 122.8
  goal: [9.98, 10.08]
- id: deploy-007/018
  start: [1.03, 6.78]
  start_heading_deg: -100.5
  goal: [5.78, 9.53]
- id: deploy-007/019
  start: [10.08, 7.38]
  start_heading_deg: 70.2
  goal: [0.68, 7.93]
- id: deploy-007/020
  start: [10.58, 5.08]
  start_heading_deg: -86.5
  goal: [1.88, 8.93]
- id: deploy-007/021
  start: [1.93, 9.28]
  start_heading_deg: -44.8
  goal: [4.17, 1.07]
- id: deploy-007/022
  start: [3.28, 6.28]
  start_heading_deg: 86.3
  goal: [2.68, 10.83]
- id: deploy-007/023
  start: [10.73, 1.53]
  start_heading_deg: 15.5
  goal: [6.12, 5.08]
- id: deploy-007/024
  start: [8.97, 4.38]
  start_heading_deg: -81.4
  goal: [3.83, 5.98]
