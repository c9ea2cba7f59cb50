# generated: askhelp scenarios generate --style val --seed 404 (scene 0)
format: askhelp-scenario/1
name: deploy-000
split: deploy
scene:
  size: [12.4, 10.6]
  wall_height: 2.6
  wall_thickness: 0.15
  floor_color: '#7f8c8d'
  wall_color: '#a7b9a5'
  ceiling_color: '#e9eef2'
  floor_texture: {kind: tiles, color2: '#5f6969', scale: 1.0}
  walls:
  - - [0.0, 0.0]
    - [12.4, 0.0]
  - - [2.49, 3.84]
    - [3.86, 3.84]
  - - [4.67, 3.84]
    - [11.07, 3.84]
  - - [11.9, 3.84]
    - [12.4, 3.84]
  - - [0.0, 4.71]
    - [0.91, 4.71]
  - - [1.89, 4.71]
    - [2.49, 4.71]
  - - [0.0, 6.01]
    - [0.69, 6.01]
  - - [1.52, 6.01]
    - [2.49, 6.01]
  - - [5.13, 6.52]
    - [7.15, 6.52]
  - - [8.13, 6.52]
    - [9.03, 6.52]
  - - [2.49, 6.69]
    - [3.54, 6.69]
  - - [4.39, 6.69]
    - [5.13, 6.69]
  - - [9.03, 7.66]
    - [9.75, 7.66]
  - - [10.7, 7.66]
    - [12.4, 7.66]
  - - [5.13, 7.77]
    - [6.96, 7.77]
  - - [7.92, 7.77]
    - [9.03, 7.77]
  - - [2.49, 7.89]
    - [3.8, 7.89]
  - - [4.72, 7.89]
    - [5.13, 7.89]
  - - [0.0, 10.6]
    - [12.4, 10.6]
  - - [0.0, 0.0]
    - [0.0, 10.6]
  - - [2.49, 0.0]
    - [2.49, 0.62]
  - - [2.49, 1.55]
    - [2.49, 10.6]
  - - [5.13, 3.84]
    - [5.13, 4.3]
  - - [5.13, 5.2]
    - [5.13, 8.67]
  - - [5.13, 9.53]
    - [5.13, 10.6]
  - - [5.55, 0.0]
    - [5.55, 1.5]
  - - [5.55, 2.42]
    - [5.55, 3.84]
  - - [8.27, 0.0]
    - [8.27, 0.62]
  - - [8.27, 1.6]
    - [8.27, 3.84]
  - - [9.03, 3.84]
    - [9.03, 10.6]
  - - [9.49, 0.0]
    - [9.49, 2.32]
  - - [9.49, 3.13]
    - [9.49, 3.84]
  - - [12.4, 0.0]
    - [12.4, 10.6]
  obstacles:
  - shape: box
    center: [9.38, 9.75]
    size: [0.79, 0.49, 1.31]
    yaw_deg: 89.3
    color: '#16a085'
  - shape: box
    center: [11.68, 9.15]
    size: [1.95, 1.23, 0.63]
    yaw_deg: 88.7
    color: '#8e44ad'
  - shape: box
    center: [10.76, 5.75]
    size: [0.49, 0.52, 0.98]
    yaw_deg: 108.5
    color: '#8e44ad'
  - shape: box
    center: [9.35, 6.27]
    size: [1.77, 0.43, 1.94]
    yaw_deg: 92.6
    color: '#ecf0f1'
  - shape: cylinder
    center: [6.49, 6.83]
    radius: 0.17
    height: 0.59
    color: '#c0392b'
  - shape: cylinder
    center: [6.57, 8.55]
    radius: 0.19
    height: 1.16
    color: '#f1c40f'
  - shape: cylinder
    center: [7.69, 8.75]
    radius: 0.19
    height: 0.6
    color: '#c0392b'
  - shape: box
    center: [7.17, 10.09]
    size: [1.78, 0.81, 0.84]
    yaw_deg: 2.1
    color: '#ecf0f1'
  - shape: box
    center: [7.29, 4.68]
    size: [1.93, 1.48, 0.51]
    yaw_deg: -2.2
    color: '#8e44ad'
  - shape: box
    center: [3.28, 9.28]
    size: [0.46, 0.47, 0.86]
    yaw_deg: 91.9
    color: '#8e44ad'
  - shape: box
    center: [3.78, 5.23]
    size: [0.49, 0.49, 0.89]
    yaw_deg: 22.0
    color: '#ecf0f1'
  - shape: box
    center: [11.25, 2.67]
    size: [0.52, 0.52, 0.91]
    yaw_deg: 6.4
    color: '#f1c40f'
  - shape: cylinder
    center: [2.82, 2.12]
    radius: 0.17
    height: 0.49
    color: '#f1c40f'
  - shape: cylinder
    center: [3.24, 3.09]
    radius: 0.18
    height: 0.67
    color: '#2e4a62'
  - shape: cylinder
    center: [5.0, 0.47]
    radius: 0.17
    height: 0.46
    color: '#2e4a62'
  - shape: cylinder
    center: [4.08, 1.11]
    radius: 0.18
    height: 0.63
    color: '#f1c40f'
  - shape: cylinder
    center: [4.06, 2.76]
    radius: 0.16
    height: 0.57
    color: '#27ae60'
  - shape: box
    center: [1.17, 7.79]
    size: [1.59, 0.73, 0.76]
    yaw_deg: 173.7
    color: '#f1c40f'
  - shape: box
    center: [1.32, 9.85]
    size: [1.93, 1.28, 0.54]
    yaw_deg: -1.1
    color: '#34495e'
  - shape: box
    center: [0.38, 1.24]
    size: [0.79, 0.54, 1.01]
    yaw_deg: 87.7
    color: '#16a085'
  - shape: cylinder
    center: [1.36, 0.78]
    radius: 0.18
    height: 0.53
    color: '#8e44ad'
episodes:
- id: deploy-000/000
  start: [11.43, 6.88]
  start_heading_deg: -88.8
  goal: [4.62, 9.43]
- id: deploy-000/001
  start: [5.83, 5.48]
  start_heading_deg: -54.7
  goal: [10.33, 10.12]
- id: deploy-000/002
  start: [11.98, 4.78]
  start_heading_deg: -33.6
  goal: [3.68, 3.38]
- id: deploy-000/003
  start: [0.43, 6.43]
  start_heading_deg: -137.1
  goal: [3.83, 9.28]
- id: deploy-000/004
  start: [6.48, 8.08]
  start_heading_deg: -101.2
  goal: [1.12, 6.12]
- id: deploy-000/005
  start: [0.88, 5.43]
  start_heading_deg: 119.4
  goal: [4.73, 0.98]
- id: deploy-000/006
  start: [4.83, 2.48]
  start_heading_deg: 32.9
  goal: [10.58, 1.33]
- id: deploy-000/007
  start: [3.68, 2.33]
  start_heading_deg: -111.8
  goal: [10.58, 9.53]
- id: deploy-000/008
  start: [4.48, 8.22]
  start_heading_deg: -96.0
  goal: [9.22, 2.53]
- id: deploy-000/009
  start: [10.12, 8.72]
  start_heading_deg: -101.3
  goal: [3.08, 0.93]
- id: deploy-000/010
  start: [5.62, 10.03]
  start_heading_deg: -38.1
  goal: [11.33, 4.12]
- id: deploy-000/011
  start: [2.27, 1.28]
  start_heading_deg: -179.0
  goal: [6.98, 7.43]
- id: deploy-000/012
  start: [6.12, 3.33]
  start_heading_deg: -60.5
  goal: [4.93, 3.18]
- id: deploy-000/013
  start: [8.38, 5.73]
  start_heading_deg: 65.3
  goal: [1.68, 8.83]
- id: deploy-000/014
  start: [1.68, 2.23]
  start_heading_deg: -83.3
  goal: [4.12, 1.73]
- id: deploy-000/015
  start: [1.23, 8.58]
  start_heading_deg: 23.1
  goal: [5.28, 1.73]
- id: deploy-000/016
  start: [10.48, 8.83]
  start_heading_deg: 167.7
  goal: [8.08, 1.33]
- id: deploy-000/017
  start: [1.93, 2.33]
  start_heading_deg: 111.2
  goal: [7.62, 6.43]
- id: deploy-000/018
  start: [5.98, 9.68]
  start_heading_deg: -173.2
  goal: [1.58, 5.28]
- id: deploy-000/019
  start: [7.83, 6.23]
  start_heading_deg: 139.8
  goal: [1.03, 6.12]
- id: deploy-000/020
  start: [11.62, 4.88]
  start_heading_deg: -155.2
  goal: [4.28, 9.83]
- id: deploy-000/021
  start: [3.58, 2.12]
  start_heading_deg: 72.7
  goal: [0.58, 6.48]
- id: deploy-000/022
  start: [10.43, 2.88]
  start_heading_deg: 108.9
  goal: [6.28, 2.38]
- id: deploy-000/023
  start: [4.93, 8.97]
  start_heading_deg: -73.9
  goal: [1.12, 2.33]
- id: deploy-000/024
  start: [1.48, 4.23]
  start_heading_deg: -118.6
  goal: [7.28, 0.83]
