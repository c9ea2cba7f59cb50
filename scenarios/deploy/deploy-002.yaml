# generated: askhelp scenarios generate --style val --seed 404 (scene 2)
format: askhelp-scenario/1
name: deploy-002
split: deploy
scene:
  size: [16.0, 12.9]
  wall_height: 2.6
  wall_thickness: 0.15
  floor_color: '#b0b7a4'
  wall_color: '#9fb0bd'
  ceiling_color: '#fafafa'
  floor_texture: {kind: checker, color2: '#84897b', scale: 1.0}
  wall_texture: {kind: stripes, color2: '#77848d', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [16.0, 0.0]
  - - [5.28, 3.17]
    - [6.5, 3.17]
  - - [7.42, 3.17]
    - [9.48, 3.17]
  - - [10.31, 3.17]
    - [14.46, 3.17]
  - - [15.34, 3.17]
    - [16.0, 3.17]
  - - [5.28, 4.33]
    - [7.06, 4.33]
  - - [7.98, 4.33]
    - [11.91, 4.33]
  - - [12.9, 4.33]
    - [14.66, 4.33]
  - - [15.6, 4.33]
    - [16.0, 4.33]
  - - [0.0, 4.66]
    - [2.54, 4.66]
  - - [3.4, 4.66]
    - [3.93, 4.66]
  - - [0.0, 5.9]
    - [2.16, 5.9]
  - - [3.02, 5.9]
    - [3.93, 5.9]
  - - [5.28, 6.85]
    - [8.94, 6.85]
  - - [8.94, 7.77]
    - [9.79, 7.77]
  - - [10.74, 7.77]
    - [14.23, 7.77]
  - - [15.23, 7.77]
    - [16.0, 7.77]
  - - [0.0, 8.62]
    - [1.07, 8.62]
  - - [1.95, 8.62]
    - [3.93, 8.62]
  - - [8.94, 8.94]
    - [10.3, 8.94]
  - - [11.28, 8.94]
    - [14.52, 8.94]
  - - [15.32, 8.94]
    - [16.0, 8.94]
  - - [5.28, 10.01]
    - [7.48, 10.01]
  - - [8.48, 10.01]
    - [8.94, 10.01]
  - - [0.0, 12.9]
    - [16.0, 12.9]
  - - [0.0, 0.0]
    - [0.0, 12.9]
  - - [3.93, 0.0]
    - [3.93, 6.93]
  - - [3.93, 7.74]
    - [3.93, 10.89]
  - - [3.93, 11.85]
    - [3.93, 12.9]
  - - [5.28, 0.0]
    - [5.28, 5.26]
  - - [5.28, 6.11]
    - [5.28, 7.52]
  - - [5.28, 9.5]
    - [5.28, 10.59]
  - - [5.28, 11.57]
    - [5.28, 12.9]
  - - [8.74, 0.0]
    - [8.74, 3.17]
  - - [8.94, 4.33]
    - [8.94, 12.9]
  - - [11.24, 0.0]
    - [11.24, 3.17]
  - - [11.64, 8.94]
    - [11.64, 9.78]
  - - [11.64, 10.62]
    - [11.64, 12.9]
  - - [13.0, 8.94]
    - [13.0, 11.64]
  - - [13.0, 12.46]
    - [13.0, 12.9]
  - - [13.36, 4.33]
    - [13.36, 7.77]
  - - [16.0, 0.0]
    - [16.0, 12.9]
  obstacles:
  - shape: cylinder
    center: [4.73, 1.96]
    radius: 0.19
    height: 0.43
    color: '#8e44ad'
  - shape: cylinder
    center: [14.49, 10.87]
    radius: 0.23
    height: 0.8
    color: '#34495e'
  - shape: box
    center: [13.34, 10.3]
    size: [0.94, 0.47, 1.31]
    yaw_deg: 91.3
    color: '#c0392b'
  - shape: cylinder
    center: [15.43, 11.83]
    radius: 0.19
    height: 0.62
    color: '#ecf0f1'
  - shape: cylinder
    center: [14.48, 12.36]
    radius: 0.19
    height: 0.55
    color: '#27ae60'
  - shape: cylinder
    center: [15.66, 10.55]
    radius: 0.2
    height: 1.21
    color: '#16a085'
  - shape: box
    center: [10.07, 12.28]
    size: [2.03, 1.03, 0.52]
    yaw_deg: 1.7
    color: '#ecf0f1'
  - shape: box
    center: [9.72, 9.72]
    size: [0.92, 0.92, 0.75]
    yaw_deg: 69.3
    color: '#ecf0f1'
  - shape: cylinder
    center: [9.8, 11.07]
    radius: 0.17
    height: 0.63
    color: '#27ae60'
  - shape: box
    center: [13.94, 5.19]
    size: [0.54, 0.53, 0.93]
    yaw_deg: 14.5
    color: '#16a085'
  - shape: box
    center: [9.87, 4.72]
    size: [0.61, 0.56, 1.2]
    yaw_deg: -0.7
    color: '#ecf0f1'
  - shape: box
    center: [6.63, 9.62]
    size: [0.93, 0.57, 1.09]
    yaw_deg: -0.7
    color: '#8e44ad'
  - shape: box
    center: [12.81, 2.02]
    size: [1.55, 0.75, 0.72]
    yaw_deg: 12.1
    color: '#f1c40f'
  - shape: cylinder
    center: [15.03, 2.0]
    radius: 0.19
    height: 0.59
    color: '#f1c40f'
  - shape: cylinder
    center: [11.69, 0.26]
    radius: 0.15
    height: 0.62
    color: '#2e4a62'
  - shape: box
    center: [14.34, 0.95]
    size: [0.54, 0.54, 0.98]
    yaw_deg: 16.3
    color: '#16a085'
  - shape: box
    center: [7.7, 0.78]
    size: [0.52, 0.52, 0.92]
    yaw_deg: 32.9
    color: '#34495e'
  - shape: cylinder
    center: [5.86, 1.53]
    radius: 0.3
    height: 0.75
    color: '#f1c40f'
  - shape: cylinder
    center: [0.96, 11.25]
    radius: 0.21
    height: 0.5
    color: '#8e44ad'
  - shape: box
    center: [1.97, 10.32]
    size: [0.54, 0.49, 0.96]
    yaw_deg: 97.9
    color: '#27ae60'
  - shape: box
    center: [1.75, 7.38]
    size: [1.51, 0.73, 0.77]
    yaw_deg: 9.9
    color: '#2e4a62'
  - shape: box
    center: [0.28, 7.56]
    size: [1.62, 0.36, 1.85]
    yaw_deg: 87.4
    color: '#f1c40f'
  - shape: box
    center: [2.3, 1.63]
    size: [1.2, 0.97, 0.72]
    yaw_deg: 45.3
    color: '#8e44ad'
  - shape: cylinder
    center: [1.23, 0.87]
    radius: 0.19
    height: 0.8
    color: '#f1c40f'
  - shape: cylinder
    center: [2.32, 3.44]
    radius: 0.23
    height: 0.41
    color: '#16a085'
episodes:
- id: deploy-002/000
  start: [15.53, 3.73]
  start_heading_deg: 57.0
  goal: [6.23, 10.38]
- id: deploy-002/001
  start: [8.58, 8.03]
  start_heading_deg: 73.6
  goal: [1.33, 1.88]
- id: deploy-002/002
  start: [14.93, 3.83]
  start_heading_deg: -117.8
  goal: [3.18, 10.98]
- id: deploy-002/003
  start: [11.33, 11.23]
  start_heading_deg: 19.2
  goal: [14.53, 5.83]
- id: deploy-002/004
  start: [5.08, 8.38]
  start_heading_deg: 119.6
  goal: [14.88, 1.48]
- id: deploy-002/005
  start: [6.33, 4.88]
  start_heading_deg: 89.4
  goal: [1.53, 2.93]
- id: deploy-002/006
  start: [4.62, 3.12]
  start_heading_deg: 137.1
  goal: [11.23, 6.53]
- id: deploy-002/007
  start: [0.68, 1.83]
  start_heading_deg: 35.4
  goal: [0.83, 9.93]
- id: deploy-002/008
  start: [6.98, 8.68]
  start_heading_deg: -84.6
  goal: [10.73, 2.68]
- id: deploy-002/009
  start: [3.28, 1.23]
  start_heading_deg: -60.6
  goal: [6.58, 0.53]
- id: deploy-002/010
  start: [10.83, 10.68]
  start_heading_deg: 60.6
  goal: [4.38, 6.98]
- id: deploy-002/011
  start: [11.28, 9.53]
  start_heading_deg: -92.6
  goal: [0.58, 5.18]
- id: deploy-002/012
  start: [13.98, 11.88]
  start_heading_deg: 29.8
  goal: [8.03, 6.48]
- id: deploy-002/013
  start: [7.58, 9.33]
  start_heading_deg: 106.6
  goal: [1.07, 3.78]
- id: deploy-002/014
  start: [13.68, 9.28]
  start_heading_deg: 111.4
  goal: [14.62, 3.62]
- id: deploy-002/015
  start: [13.78, 9.47]
  start_heading_deg: -124.0
  goal: [8.08, 2.53]
- id: deploy-002/016
  start: [4.83, 11.68]
  start_heading_deg: 33.1
  goal: [10.83, 9.58]
- id: deploy-002/017
  start: [3.53, 2.73]
  start_heading_deg: -36.1
  goal: [1.53, 4.98]
- id: deploy-002/018
  start: [4.58, 11.98]
  start_heading_deg: -8.5
  goal: [7.48, 9.12]
- id: deploy-002/019
  start: [4.88, 7.93]
  start_heading_deg: 53.0
  goal: [14.33, 10.12]
- id: deploy-002/020
  start: [11.28, 10.58]
  start_heading_deg: -147.4
  goal: [4.83, 5.83]
- id: deploy-002/021
  start: [13.78, 7.12]
  start_heading_deg: -152.5
  goal: [8.33, 8.62]
- id: deploy-002/022
  start: [2.98, 9.33]
  start_heading_deg: -1.6
  goal: [7.33, 9.43]
- id: deploy-002/023
  start: [3.18, 7.58]
  start_heading_deg: 94.0
  goal: [2.48, 11.88]
- id: deploy-002/024
  start: [1.12, 10.23]
  start_heading_deg: 32.7
  goal: [7.68, 2.27]
