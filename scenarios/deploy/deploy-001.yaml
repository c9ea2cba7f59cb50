# generated: askhelp scenarios generate --style val --seed 404 (scene 1)
format: askhelp-scenario/1
name: deploy-001
split: deploy
scene:
  size: [13.4, 10.2]
  wall_height: 2.6
  wall_thickness: 0.15
  floor_color: '#d2cfc6'
  wall_color: '#a7b9a5'
  ceiling_color: '#fafafa'
  floor_texture: {kind: tiles, color2: '#9d9b94', scale: 1.0}
  wall_texture: {kind: tiles, color2: '#7d8a7b', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [13.4, 0.0]
  - - [0.0, 2.74]
    - [1.1, 2.74]
  - - [1.94, 2.74]
    - [4.64, 2.74]
  - - [5.5, 2.74]
    - [9.06, 2.74]
  - - [10.38, 3.07]
    - [11.33, 3.07]
  - - [12.17, 3.07]
    - [13.4, 3.07]
  - - [0.0, 3.86]
    - [0.91, 3.86]
  - - [1.89, 3.86]
    - [6.23, 3.86]
  - - [7.16, 3.86]
    - [9.06, 3.86]
  - - [10.38, 4.24]
    - [11.76, 4.24]
  - - [12.63, 4.24]
    - [13.4, 4.24]
  - - [0.0, 6.37]
    - [2.45, 6.37]
  - - [3.32, 6.37]
    - [4.31, 6.37]
  - - [10.38, 6.99]
    - [13.4, 6.99]
  - - [4.31, 7.38]
    - [9.06, 7.38]
  - - [0.0, 7.74]
    - [1.94, 7.74]
  - - [2.83, 7.74]
    - [4.31, 7.74]
  - - [0.0, 10.2]
    - [13.4, 10.2]
  - - [0.0, 0.0]
    - [0.0, 10.2]
  - - [2.48, 0.0]
    - [2.48, 1.0]
  - - [2.48, 1.93]
    - [2.48, 2.74]
  - - [3.85, 0.0]
    - [3.85, 0.3]
  - - [3.85, 1.25]
    - [3.85, 2.74]
  - - [4.31, 3.86]
    - [4.31, 10.2]
  - - [6.3, 0.0]
    - [6.3, 2.74]
  - - [9.06, 0.0]
    - [9.06, 1.47]
  - - [9.06, 2.35]
    - [9.06, 5.89]
  - - [9.06, 6.72]
    - [9.06, 8.7]
  - - [9.06, 9.6]
    - [9.06, 10.2]
  - - [10.38, 0.0]
    - [10.38, 5.0]
  - - [10.38, 5.85]
    - [10.38, 7.95]
  - - [10.38, 9.58]
    - [10.38, 10.2]
  - - [13.4, 0.0]
    - [13.4, 10.2]
  obstacles:
  - shape: cylinder
    center: [12.21, 7.45]
    radius: 0.19
    height: 0.59
    color: '#2e4a62'
  - shape: box
    center: [12.91, 8.52]
    size: [0.53, 0.46, 0.97]
    yaw_deg: 59.1
    color: '#c0392b'
  - shape: cylinder
    center: [10.82, 7.34]
    radius: 0.2
    height: 0.81
    color: '#c0392b'
  - shape: box
    center: [11.87, 9.84]
    size: [0.69, 0.5, 1.28]
    yaw_deg: -1.5
    color: '#ecf0f1'
  - shape: cylinder
    center: [13.1, 7.38]
    radius: 0.16
    height: 0.59
    color: '#f1c40f'
  - shape: cylinder
    center: [12.58, 5.69]
    radius: 0.3
    height: 1.16
    color: '#34495e'
  - shape: cylinder
    center: [11.02, 6.22]
    radius: 0.18
    height: 0.55
    color: '#ecf0f1'
  - shape: box
    center: [12.27, 1.09]
    size: [0.53, 0.45, 0.95]
    yaw_deg: 40.5
    color: '#ecf0f1'
  - shape: cylinder
    center: [11.24, 0.81]
    radius: 0.23
    height: 0.42
    color: '#8e44ad'
  - shape: cylinder
    center: [10.82, 2.17]
    radius: 0.21
    height: 0.62
    color: '#34495e'
  - shape: cylinder
    center: [6.63, 9.42]
    radius: 0.21
    height: 0.6
    color: '#c0392b'
  - shape: cylinder
    center: [7.36, 8.21]
    radius: 0.17
    height: 0.44
    color: '#2e4a62'
  - shape: cylinder
    center: [5.7, 5.12]
    radius: 0.19
    height: 1.29
    color: '#c0392b'
  - shape: box
    center: [7.82, 6.75]
    size: [0.5, 0.52, 1.0]
    yaw_deg: 111.1
    color: '#2e4a62'
  - shape: box
    center: [7.45, 5.46]
    size: [0.45, 0.51, 0.91]
    yaw_deg: 80.5
    color: '#2e4a62'
  - shape: cylinder
    center: [5.58, 6.33]
    radius: 0.2
    height: 0.64
    color: '#c0392b'
  - shape: box
    center: [2.93, 4.86]
    size: [1.33, 0.85, 0.73]
    yaw_deg: 40.7
    color: '#f1c40f'
  - shape: box
    center: [0.26, 5.21]
    size: [1.69, 0.3, 1.23]
    yaw_deg: 91.1
    color: '#c0392b'
  - shape: cylinder
    center: [1.39, 5.19]
    radius: 0.28
    height: 0.72
    color: '#c0392b'
  - shape: box
    center: [7.03, 0.39]
    size: [1.05, 0.58, 1.27]
    yaw_deg: -2.2
    color: '#27ae60'
  - shape: box
    center: [7.48, 2.37]
    size: [1.01, 0.54, 1.25]
    yaw_deg: 0.3
    color: '#8e44ad'
  - shape: cylinder
    center: [3.43, 1.75]
    radius: 0.18
    height: 0.43
    color: '#2e4a62'
  - shape: box
    center: [1.25, 0.7]
    size: [0.5, 0.52, 0.98]
    yaw_deg: 8.2
    color: '#c0392b'
episodes:
- id: deploy-001/000
  start: [4.88, 1.43]
  start_heading_deg: 173.1
  goal: [3.12, 9.78]
- id: deploy-001/001
  start: [11.93, 5.08]
  start_heading_deg: -122.4
  goal: [3.73, 9.43]
- id: deploy-001/002
  start: [2.98, 9.58]
  start_heading_deg: -23.3
  goal: [3.53, 0.88]
- id: deploy-001/003
  start: [4.12, 0.73]
  start_heading_deg: 94.6
  goal: [12.43, 5.03]
- id: deploy-001/004
  start: [1.73, 5.62]
  start_heading_deg: -10.6
  goal: [6.73, 8.68]
- id: deploy-001/005
  start: [0.83, 4.42]
  start_heading_deg: 38.6
  goal: [4.73, 1.78]
- id: deploy-001/006
  start: [2.98, 6.12]
  start_heading_deg: 136.3
  goal: [8.18, 1.58]
- id: deploy-001/007
  start: [11.62, 2.18]
  start_heading_deg: -103.7
  goal: [4.62, 2.08]
- id: deploy-001/008
  start: [12.03, 3.83]
  start_heading_deg: 120.5
  goal: [2.23, 1.43]
- id: deploy-001/009
  start: [2.98, 0.33]
  start_heading_deg: -175.7
  goal: [6.23, 6.78]
- id: deploy-001/010
  start: [12.18, 5.23]
  start_heading_deg: 179.7
  goal: [8.53, 4.88]
- id: deploy-001/011
  start: [2.98, 6.83]
  start_heading_deg: 62.1
  goal: [10.98, 8.97]
- id: deploy-001/012
  start: [7.12, 9.62]
  start_heading_deg: 68.5
  goal: [1.07, 4.73]
- id: deploy-001/013
  start: [6.93, 3.58]
  start_heading_deg: -16.7
  goal: [1.83, 0.73]
- id: deploy-001/014
  start: [12.48, 1.83]
  start_heading_deg: -66.6
  goal: [8.47, 9.08]
- id: deploy-001/015
  start: [4.33, 0.98]
  start_heading_deg: 55.1
  goal: [8.43, 9.47]
- id: deploy-001/016
  start: [2.08, 3.23]
  start_heading_deg: -61.4
  goal: [5.53, 0.43]
- id: deploy-001/017
  start: [3.68, 8.72]
  start_heading_deg: 158.4
  goal: [2.48, 3.28]
- id: deploy-001/018
  start: [6.58, 6.23]
  start_heading_deg: 75.2
  goal: [0.62, 1.23]
- id: deploy-001/019
  start: [8.58, 2.02]
  start_heading_deg: -143.4
  goal: [1.28, 3.03]
- id: deploy-001/020
  start: [4.67, 1.53]
  start_heading_deg: -150.5
  goal: [5.88, 4.53]
- id: deploy-001/021
  start: [8.03, 9.33]
  start_heading_deg: 83.1
  goal: [2.53, 1.53]
- id: deploy-001/022
  start: [1.73, 9.18]
  start_heading_deg: 148.3
  goal: [9.33, 9.18]
- id: deploy-001/023
  start: [7.28, 8.62]
  start_heading_deg: 120.7
  goal: [9.43, 6.33]
- id: deploy-001/024
  start: [0.58, 8.88]
  start_heading_deg: 1.2
  goal: [8.28, 7.03]
