# generated: askhelp scenarios generate --style val --seed 404 (scene 11)
format: askhelp-scenario/1
name: deploy-011
split: deploy
scene:
  size: [13.0, 9.5]
  wall_height: 2.6
  wall_thickness: 0.15
  floor_color: '#d2cfc6'
  wall_color: '#8fa6b2'
  ceiling_color: '#fafafa'
  floor_texture: {kind: tiles, color2: '#9d9b94', scale: 1.0}
  walls:
  - - [0.0, 0.0]
    - [13.0, 0.0]
  - - [0.0, 3.78]
    - [0.65, 3.78]
  - - [1.48, 3.78]
    - [3.57, 3.78]
  - - [4.56, 3.78]
    - [5.06, 3.78]
  - - [5.06, 4.59]
    - [7.64, 4.59]
  - - [8.51, 4.59]
    - [11.58, 4.59]
  - - [12.56, 4.59]
    - [13.0, 4.59]
  - - [5.06, 5.93]
    - [5.69, 5.93]
  - - [6.55, 5.93]
    - [10.69, 5.93]
  - - [11.56, 5.93]
    - [13.0, 5.93]
  - - [0.0, 6.99]
    - [0.56, 6.99]
  - - [1.37, 6.99]
    - [2.49, 6.99]
  - - [2.49, 7.07]
    - [2.95, 7.07]
  - - [3.85, 7.07]
    - [5.06, 7.07]
  - - [0.0, 9.5]
    - [13.0, 9.5]
  - - [0.0, 0.0]
    - [0.0, 9.5]
  - - [2.49, 3.78]
    - [2.49, 5.08]
  - - [2.49, 6.06]
    - [2.49, 7.38]
  - - [2.49, 9.18]
    - [2.49, 9.5]
  - - [2.58, 0.0]
    - [2.58, 3.78]
  - - [5.06, 0.0]
    - [5.06, 7.6]
  - - [5.06, 8.51]
    - [5.06, 9.5]
  - - [9.2, 0.0]
    - [9.2, 2.88]
  - - [9.2, 3.8]
    - [9.2, 4.59]
  - - [9.24, 5.93]
    - [9.24, 6.29]
  - - [9.24, 9.02]
    - [9.24, 9.5]
  - - [10.37, 5.93]
    - [10.37, 9.5]
  - - [10.55, 0.0]
    - [10.55, 1.9]
  - - [10.55, 2.9]
    - [10.55, 4.59]
  - - [13.0, 0.0]
    - [13.0, 9.5]
  obstacles:
  - shape: box
    center: [11.61, 7.64]
    size: [1.42, 0.97, 0.77]
    yaw_deg: 32.5
    color: '#c0392b'
  - shape: box
    center: [11.65, 9.18]
    size: [1.74, 0.42, 1.82]
    yaw_deg: -0.2
    color: '#ecf0f1'
  - shape: box
    center: [8.09, 9.17]
    size: [1.39, 0.44, 1.71]
    yaw_deg: -2.7
    color: '#f1c40f'
  - shape: box
    center: [7.2, 6.65]
    size: [0.96, 0.61, 0.76]
    yaw_deg: 30.7
    color: '#34495e'
  - shape: cylinder
    center: [10.19, 1.5]
    radius: 0.16
    height: 0.41
    color: '#16a085'
  - shape: box
    center: [11.7, 1.11]
    size: [1.05, 0.93, 0.76]
    yaw_deg: 42.1
    color: '#ecf0f1'
  - shape: box
    center: [11.19, 3.88]
    size: [0.55, 0.52, 0.95]
    yaw_deg: 48.7
    color: '#27ae60'
  - shape: box
    center: [6.13, 3.23]
    size: [1.5, 0.62, 0.76]
    yaw_deg: 171.2
    color: '#34495e'
  - shape: box
    center: [5.4, 0.76]
    size: [0.78, 0.47, 1.14]
    yaw_deg: 90.0
    color: '#2e4a62'
  - shape: box
    center: [4.07, 9.12]
    size: [0.96, 0.56, 1.36]
    yaw_deg: 0.9
    color: '#8e44ad'
  - shape: box
    center: [4.2, 5.34]
    size: [0.53, 0.48, 0.97]
    yaw_deg: 53.5
    color: '#f1c40f'
  - shape: cylinder
    center: [3.05, 4.64]
    radius: 0.25
    height: 0.5
    color: '#ecf0f1'
  - shape: cylinder
    center: [1.38, 8.16]
    radius: 0.23
    height: 0.52
    color: '#c0392b'
  - shape: box
    center: [2.95, 0.87]
    size: [1.13, 0.53, 1.18]
    yaw_deg: 91.5
    color: '#27ae60'
  - shape: box
    center: [4.34, 1.32]
    size: [0.53, 0.55, 0.9]
    yaw_deg: 67.4
    color: '#8e44ad'
  - shape: box
    center: [0.79, 2.65]
    size: [0.5, 0.54, 0.99]
    yaw_deg: 38.6
    color: '#2e4a62'
  - shape: cylinder
    center: [0.83, 1.06]
    radius: 0.21
    height: 0.51
    color: '#f1c40f'
  - shape: cylinder
    center: [2.03, 1.94]
    radius: 0.23
    height: 0.62
    color: '#c0392b'
episodes:
- id: deploy-011/000
  start: [12.62, 1.93]
  start_heading_deg: -76.3
  goal: [12.03, 6.53]
- id: deploy-011/001
  start: [8.47, 0.68]
  start_heading_deg: 111.6
  goal: [11.83, 2.58]
- id: deploy-011/002
  start: [11.48, 3.12]
  start_heading_deg: 51.7
  goal: [3.43, 8.62]
- id: deploy-011/003
  start: [8.68, 6.98]
  start_heading_deg: -29.0
  goal: [12.18, 2.23]
- id: deploy-011/004
  start: [1.73, 4.73]
  start_heading_deg: -65.8
  goal: [7.83, 7.53]
- id: deploy-011/005
  start: [1.28, 3.03]
  start_heading_deg: 153.1
  goal: [7.98, 4.78]
- id: deploy-011/006
  start: [6.98, 3.88]
  start_heading_deg: -120.1
  goal: [3.58, 4.48]
- id: deploy-011/007
  start: [4.62, 2.27]
  start_heading_deg: 145.5
  goal: [7.58, 3.03]
- id: deploy-011/008
  start: [7.53, 4.08]
  start_heading_deg: -112.2
  goal: [8.47, 8.12]
- id: deploy-011/009
  start: [3.58, 8.43]
  start_heading_deg: -19.5
  goal: [6.33, 0.78]
- id: deploy-011/010
  start: [10.73, 5.43]
  start_heading_deg: 134.1
  goal: [3.38, 8.47]
- id: deploy-011/011
  start: [11.88, 2.58]
  start_heading_deg: -110.5
  goal: [9.68, 7.08]
- id: deploy-011/012
  start: [10.93, 2.62]
  start_heading_deg: -53.3
  goal: [0.88, 7.33]
- id: deploy-011/013
  start: [3.98, 6.38]
  start_heading_deg: -78.7
  goal: [7.28, 0.33]
- id: deploy-011/014
  start: [9.33, 7.78]
  start_heading_deg: 93.8
  goal: [4.62, 3.33]
- id: deploy-011/015
  start: [9.53, 2.58]
  start_heading_deg: 166.5
  goal: [9.93, 7.12]
- id: deploy-011/016
  start: [11.28, 2.18]
  start_heading_deg: -42.4
  goal: [3.18, 2.62]
- id: deploy-011/017
  start: [11.18, 1.78]
  start_heading_deg: -86.5
  goal: [1.88, 4.12]
- id: deploy-011/018
  start: [8.47, 1.53]
  start_heading_deg: -5.3
  goal: [0.38, 8.47]
- id: deploy-011/019
  start: [10.18, 5.03]
  start_heading_deg: 123.6
  goal: [2.53, 5.68]
- id: deploy-011/020
  start: [3.62, 5.08]
  start_heading_deg: -63.3
  goal: [5.78, 9.18]
- id: deploy-011/021
  start: [7.08, 8.72]
  start_heading_deg: -4.5
  goal: [8.68, 2.18]
- id: deploy-011/022
  start: [12.33, 5.43]
  start_heading_deg: 104.7
  goal: [3.43, 1.62]
- id: deploy-011/023
  start: [4.33, 0.33]
  start_heading_deg: 51.0
  goal: [5.83, 9.12]
- id: deploy-011/024
  start: [8.97, 5.33]
  start_heading_deg: 125.1
  goal: [4.48, 7.83]
