# generated: askhelp scenarios generate --style val --seed 404 (scene 6)
format: askhelp-scenario/1
name: deploy-006
split: deploy
scene:
  size: [14.5, 11.6]
  wall_height: 2.6
  wall_thickness: 0.15
  floor_color: '#d2cfc6'
  wall_color: '#a9c3d1'
  ceiling_color: '#e9eef2'
  floor_texture: {kind: tiles, color2: '#9d9b94', scale: 1.0}
  wall_texture: {kind: stripes, color2: '#7e929c', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [14.5, 0.0]
  - - [2.59, 2.43]
    - [4.08, 2.43]
  - - [4.99, 2.43]
    - [6.46, 2.43]
  - - [7.41, 2.43]
    - [8.56, 2.43]
  - - [0.0, 2.48]
    - [0.56, 2.48]
  - - [1.44, 2.48]
    - [2.59, 2.48]
  - - [9.85, 2.53]
    - [12.07, 2.53]
  - - [12.96, 2.53]
    - [14.5, 2.53]
  - - [2.59, 3.53]
    - [3.16, 3.53]
  - - [4.02, 3.53]
    - [7.1, 3.53]
  - - [8.03, 3.53]
    - [8.56, 3.53]
  - - [9.85, 3.86]
    - [11.01, 3.86]
  - - [11.89, 3.86]
    - [14.5, 3.86]
  - - [0.0, 4.9]
    - [0.89, 4.9]
  - - [1.86, 4.9]
    - [2.59, 4.9]
  - - [9.85, 7.29]
    - [11.39, 7.29]
  - - [12.25, 7.29]
    - [14.5, 7.29]
  - - [0.0, 7.43]
    - [4.07, 7.43]
  - - [4.92, 7.43]
    - [6.62, 7.43]
  - - [7.55, 7.43]
    - [8.56, 7.43]
  - - [9.85, 8.58]
    - [10.32, 8.58]
  - - [11.2, 8.58]
    - [14.5, 8.58]
  - - [0.0, 11.6]
    - [14.5, 11.6]
  - - [0.0, 0.0]
    - [0.0, 11.6]
  - - [2.59, 0.0]
    - [2.59, 0.97]
  - - [2.59, 1.89]
    - [2.59, 7.43]
  - - [3.75, 7.43]
    - [3.75, 8.69]
  - - [3.75, 9.59]
    - [3.75, 11.6]
  - - [5.23, 3.53]
    - [5.23, 7.43]
  - - [5.52, 0.0]
    - [5.52, 2.43]
  - - [6.15, 7.43]
    - [6.15, 11.6]
  - - [8.56, 0.0]
    - [8.56, 0.98]
  - - [8.56, 1.9]
    - [8.56, 5.36]
  - - [8.56, 6.17]
    - [8.56, 9.14]
  - - [8.56, 9.97]
    - [8.56, 11.6]
  - - [9.85, 0.0]
    - [9.85, 5.29]
  - - [9.85, 6.27]
    - [9.85, 9.91]
  - - [9.85, 10.78]
    - [9.85, 11.6]
  - - [14.5, 0.0]
    - [14.5, 11.6]
  obstacles:
  - shape: cylinder
    center: [9.29, 8.36]
    radius: 0.3
    height: 0.72
    color: '#8e44ad'
  - shape: cylinder
    center: [12.4, 10.46]
    radius: 0.21
    height: 0.67
    color: '#c0392b'
  - shape: box
    center: [12.62, 4.89]
    size: [0.49, 0.49, 0.99]
    yaw_deg: 60.8
    color: '#c0392b'
  - shape: box
    center: [14.16, 4.79]
    size: [0.76, 0.46, 1.36]
    yaw_deg: 88.2
    color: '#27ae60'
  - shape: cylinder
    center: [10.8, 0.97]
    radius: 0.23
    height: 0.63
    color: '#16a085'
  - shape: cylinder
    center: [7.1, 11.15]
    radius: 0.18
    height: 0.58
    color: '#c0392b'
  - shape: cylinder
    center: [6.78, 10.05]
    radius: 0.18
    height: 0.43
    color: '#16a085'
  - shape: cylinder
    center: [5.02, 10.14]
    radius: 0.22
    height: 1.11
    color: '#34495e'
  - shape: cylinder
    center: [5.79, 7.86]
    radius: 0.25
    height: 1.11
    color: '#c0392b'
  - shape: box
    center: [5.51, 8.98]
    size: [0.5, 0.47, 1.0]
    yaw_deg: 60.4
    color: '#16a085'
  - shape: box
    center: [1.65, 7.71]
    size: [1.37, 0.35, 1.54]
    yaw_deg: -2.9
    color: '#27ae60'
  - shape: cylinder
    center: [0.41, 8.66]
    radius: 0.22
    height: 0.96
    color: '#27ae60'
  - shape: box
    center: [7.35, 6.27]
    size: [0.47, 0.46, 0.96]
    yaw_deg: 128.2
    color: '#f1c40f'
  - shape: box
    center: [4.33, 4.55]
    size: [0.52, 0.52, 0.97]
    yaw_deg: 136.2
    color: '#34495e'
  - shape: box
    center: [6.77, 1.23]
    size: [0.47, 0.48, 0.95]
    yaw_deg: 136.6
    color: '#2e4a62'
  - shape: box
    center: [2.32, 6.42]
    size: [1.08, 0.32, 1.8]
    yaw_deg: 90.3
    color: '#27ae60'
  - shape: cylinder
    center: [0.93, 0.51]
    radius: 0.22
    height: 0.48
    color: '#16a085'
episodes:
- id: deploy-006/000
  start: [0.88, 1.62]
  start_heading_deg: 119.1
  goal: [11.18, 1.78]
- id: deploy-006/001
  start: [12.43, 2.33]
  start_heading_deg: 52.3
  goal: [6.83, 5.43]
- id: deploy-006/002
  start: [3.12, 1.93]
  start_heading_deg: -149.6
  goal: [9.53, 9.28]
- id: deploy-006/003
  start: [9.28, 7.73]
  start_heading_deg: -154.2
  goal: [13.62, 10.53]
- id: deploy-006/004
  start: [9.62, 5.62]
  start_heading_deg: -27.1
  goal: [13.98, 9.62]
- id: deploy-006/005
  start: [7.43, 2.02]
  start_heading_deg: 48.5
  goal: [4.67, 1.73]
- id: deploy-006/006
  start: [10.28, 6.48]
  start_heading_deg: -70.4
  goal: [1.88, 8.28]
- id: deploy-006/007
  start: [5.03, 8.47]
  start_heading_deg: 137.8
  goal: [9.33, 7.43]
- id: deploy-006/008
  start: [6.43, 6.12]
  start_heading_deg: 146.2
  goal: [5.78, 10.08]
- id: deploy-006/009
  start: [7.48, 9.08]
  start_heading_deg: 0.1
  goal: [4.67, 7.98]
- id: deploy-006/010
  start: [8.08, 11.03]
  start_heading_deg: -146.0
  goal: [5.83, 10.58]
- id: deploy-006/011
  start: [0.88, 6.08]
  start_heading_deg: 171.3
  goal: [3.03, 4.78]
- id: deploy-006/012
  start: [0.33, 2.08]
  start_heading_deg: 84.2
  goal: [13.78, 11.03]
- id: deploy-006/013
  start: [7.78, 2.98]
  start_heading_deg: -162.0
  goal: [10.78, 6.78]
- id: deploy-006/014
  start: [3.18, 1.48]
  start_heading_deg: -174.5
  goal: [4.38, 3.18]
- id: deploy-006/015
  start: [5.98, 1.28]
  start_heading_deg: 35.4
  goal: [6.58, 6.03]
- id: deploy-006/016
  start: [4.93, 1.28]
  start_heading_deg: 9.0
  goal: [8.93, 1.58]
- id: deploy-006/017
  start: [9.53, 2.98]
  start_heading_deg: 119.9
  goal: [4.23, 10.62]
- id: deploy-006/018
  start: [6.03, 3.03]
  start_heading_deg: 14.3
  goal: [7.88, 9.33]
- id: deploy-006/019
  start: [13.88, 10.88]
  start_heading_deg: 90.9
  goal: [4.33, 2.83]
- id: deploy-006/020
  start: [11.33, 1.03]
  start_heading_deg: -121.8
  goal: [9.28, 11.12]
- id: deploy-006/021
  start: [7.23, 7.68]
  start_heading_deg: -79.9
  goal: [11.88, 7.62]
- id: deploy-006/022
  start: [12.83, 1.88]
  start_heading_deg: -4.0
  goal: [9.53, 0.33]
- id: deploy-006/023
  start: [2.88, 10.58]
  start_heading_deg: 98.9
  goal: [7.98, 6.38]
- id: deploy-006/024
  start: [8.08, 1.78]
  start_heading_deg: 154.9
  goal: [12.73, 3.12]
