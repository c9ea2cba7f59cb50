# generated: askhelp scenarios generate --style val --seed 404 (scene 3)
format: askhelp-scenario/1
name: deploy-003
split: deploy
scene:
  size: [15.2, 11.9]
  wall_height: 2.6
  wall_thickness: 0.15
  floor_color: '#c9c9c9'
  wall_color: '#a9c3d1'
  ceiling_color: '#fafafa'
  floor_texture: {kind: tiles, color2: '#969696', scale: 1.0}
  wall_texture: {kind: tiles, color2: '#7e929c', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [15.2, 0.0]
  - - [0.0, 3.0]
    - [1.39, 3.0]
  - - [2.36, 3.0]
    - [3.43, 3.0]
  - - [4.38, 3.0]
    - [5.12, 3.0]
  - - [6.27, 3.4]
    - [12.7, 3.4]
  - - [13.69, 3.4]
    - [15.2, 3.4]
  - - [0.0, 4.2]
    - [0.49, 4.2]
  - - [1.35, 4.2]
    - [3.84, 4.2]
  - - [4.74, 4.2]
    - [5.12, 4.2]
  - - [10.81, 6.9]
    - [15.2, 6.9]
  - - [0.0, 7.28]
    - [0.63, 7.28]
  - - [1.47, 7.28]
    - [5.12, 7.28]
  - - [6.27, 7.84]
    - [6.6, 7.84]
  - - [7.5, 7.84]
    - [9.63, 7.84]
  - - [0.0, 8.67]
    - [0.37, 8.67]
  - - [1.3, 8.67]
    - [5.12, 8.67]
  - - [6.27, 9.02]
    - [9.63, 9.02]
  - - [10.81, 9.47]
    - [11.31, 9.47]
  - - [12.28, 9.47]
    - [15.2, 9.47]
  - - [0.0, 11.9]
    - [15.2, 11.9]
  - - [0.0, 0.0]
    - [0.0, 11.9]
  - - [2.47, 8.67]
    - [2.47, 11.9]
  - - [2.5, 4.2]
    - [2.5, 7.28]
  - - [2.68, 0.0]
    - [2.68, 1.6]
  - - [2.68, 2.57]
    - [2.68, 3.0]
  - - [5.12, 0.0]
    - [5.12, 1.62]
  - - [5.12, 2.58]
    - [5.12, 10.32]
  - - [5.12, 11.27]
    - [5.12, 11.9]
  - - [6.27, 0.0]
    - [6.27, 2.18]
  - - [6.27, 2.99]
    - [6.27, 5.52]
  - - [6.27, 6.4]
    - [6.27, 10.52]
  - - [6.27, 11.35]
    - [6.27, 11.9]
  - - [9.63, 3.4]
    - [9.63, 4.14]
  - - [9.63, 7.0]
    - [9.63, 11.9]
  - - [10.81, 3.4]
    - [10.81, 4.82]
  - - [10.81, 5.66]
    - [10.81, 7.32]
  - - [10.81, 8.12]
    - [10.81, 10.56]
  - - [10.81, 11.54]
    - [10.81, 11.9]
  - - [11.01, 0.0]
    - [11.01, 3.4]
  - - [15.2, 0.0]
    - [15.2, 11.9]
  obstacles:
  - shape: cylinder
    center: [5.84, 9.55]
    radius: 0.19
    height: 0.51
    color: '#2e4a62'
  - shape: box
    center: [12.95, 11.27]
    size: [2.0, 1.05, 0.52]
    yaw_deg: 2.3
    color: '#c0392b'
  - shape: box
    center: [13.4, 9.81]
    size: [1.04, 0.47, 1.39]
    yaw_deg: 1.5
    color: '#27ae60'
  - shape: box
    center: [14.84, 10.05]
    size: [0.75, 0.5, 1.37]
    yaw_deg: 92.4
    color: '#27ae60'
  - shape: box
    center: [14.58, 8.14]
    size: [1.92, 1.02, 0.51]
    yaw_deg: 91.0
    color: '#34495e'
  - shape: box
    center: [14.93, 6.02]
    size: [0.91, 0.33, 1.65]
    yaw_deg: 90.7
    color: '#2e4a62'
  - shape: box
    center: [13.0, 5.52]
    size: [1.24, 0.68, 0.77]
    yaw_deg: 152.5
    color: '#27ae60'
  - shape: cylinder
    center: [14.85, 4.48]
    radius: 0.19
    height: 1.28
    color: '#8e44ad'
  - shape: box
    center: [8.28, 5.93]
    size: [0.93, 0.82, 0.77]
    yaw_deg: 107.0
    color: '#27ae60'
  - shape: cylinder
    center: [8.62, 4.53]
    radius: 0.27
    height: 0.68
    color: '#2e4a62'
  - shape: cylinder
    center: [13.06, 2.04]
    radius: 0.22
    height: 0.71
    color: '#16a085'
  - shape: box
    center: [14.42, 1.33]
    size: [1.98, 1.34, 0.53]
    yaw_deg: 87.6
    color: '#c0392b'
  - shape: box
    center: [11.96, 0.3]
    size: [1.47, 0.4, 1.3]
    yaw_deg: 0.9
    color: '#27ae60'
  - shape: box
    center: [11.94, 2.17]
    size: [0.5, 0.51, 0.94]
    yaw_deg: 25.5
    color: '#8e44ad'
  - shape: box
    center: [2.8, 10.02]
    size: [1.2, 0.44, 1.44]
    yaw_deg: 87.1
    color: '#f1c40f'
  - shape: box
    center: [3.04, 6.05]
    size: [2.19, 0.86, 0.79]
    yaw_deg: 90.8
    color: '#34495e'
  - shape: box
    center: [4.77, 6.39]
    size: [0.97, 0.49, 1.3]
    yaw_deg: 92.7
    color: '#8e44ad'
  - shape: box
    center: [0.52, 5.98]
    size: [0.5, 0.45, 0.87]
    yaw_deg: 19.1
    color: '#f1c40f'
  - shape: box
    center: [3.44, 0.76]
    size: [0.47, 0.5, 0.92]
    yaw_deg: 28.2
    color: '#2e4a62'
episodes:
- id: deploy-003/000
  start: [1.78, 2.02]
  start_heading_deg: 126.5
  goal: [14.53, 11.12]
- id: deploy-003/001
  start: [4.28, 10.73]
  start_heading_deg: 121.0
  goal: [11.83, 4.58]
- id: deploy-003/002
  start: [8.38, 2.12]
  start_heading_deg: -145.0
  goal: [7.68, 4.53]
- id: deploy-003/003
  start: [3.73, 3.48]
  start_heading_deg: -108.0
  goal: [9.28, 3.93]
- id: deploy-003/004
  start: [4.23, 9.47]
  start_heading_deg: 101.1
  goal: [5.93, 6.73]
- id: deploy-003/005
  start: [10.98, 5.23]
  start_heading_deg: -147.9
  goal: [8.28, 10.18]
- id: deploy-003/006
  start: [8.83, 10.88]
  start_heading_deg: -57.6
  goal: [11.48, 10.12]
- id: deploy-003/007
  start: [12.38, 1.58]
  start_heading_deg: 162.5
  goal: [11.33, 7.93]
- id: deploy-003/008
  start: [10.43, 6.23]
  start_heading_deg: -177.2
  goal: [8.08, 8.47]
- id: deploy-003/009
  start: [10.23, 6.58]
  start_heading_deg: 71.4
  goal: [6.93, 10.18]
- id: deploy-003/010
  start: [3.28, 7.98]
  start_heading_deg: 160.6
  goal: [9.62, 6.53]
- id: deploy-003/011
  start: [4.62, 8.08]
  start_heading_deg: -114.4
  goal: [4.48, 4.83]
- id: deploy-003/012
  start: [11.28, 11.08]
  start_heading_deg: 172.6
  goal: [14.83, 2.98]
- id: deploy-003/013
  start: [8.33, 7.28]
  start_heading_deg: 82.9
  goal: [8.38, 11.23]
- id: deploy-003/014
  start: [1.93, 10.73]
  start_heading_deg: 63.7
  goal: [9.18, 2.23]
- id: deploy-003/015
  start: [6.73, 0.58]
  start_heading_deg: -92.5
  goal: [1.83, 1.28]
- id: deploy-003/016
  start: [8.12, 10.88]
  start_heading_deg: 18.1
  goal: [14.68, 3.83]
- id: deploy-003/017
  start: [13.23, 3.53]
  start_heading_deg: 119.2
  goal: [8.62, 1.48]
- id: deploy-003/018
  start: [6.88, 4.17]
  start_heading_deg: 10.9
  goal: [3.78, 1.58]
- id: deploy-003/019
  start: [1.23, 8.28]
  start_heading_deg: 119.1
  goal: [12.43, 4.17]
- id: deploy-003/020
  start: [13.93, 4.98]
  start_heading_deg: 74.8
  goal: [14.23, 10.62]
- id: deploy-003/021
  start: [7.23, 6.48]
  start_heading_deg: 49.9
  goal: [3.83, 1.88]
- id: deploy-003/022
  start: [11.73, 1.43]
  start_heading_deg: 166.3
  goal: [5.73, 6.33]
- id: deploy-003/023
  start: [8.33, 8.38]
  start_heading_deg: 67.9
  goal: [10.03, 5.73]
- id: deploy-003/024
  start: [14.83, 2.73]
  start_heading_deg: -135.0
  goal: [7.98, 2.43]
