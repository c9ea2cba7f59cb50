# generated: askhelp scenarios generate --style val --seed 404 (scene 18)
format: askhelp-scenario/1
name: deploy-018
split: deploy
scene:
  size: [16.2, 11.1]
  wall_height: 2.6
  wall_thickness: 0.15
  floor_color: '#c9c9c9'
  wall_color: '#b7cbbf'
  ceiling_color: '#fafafa'
  floor_texture: {kind: tiles, color2: '#969696', scale: 1.0}
  wall_texture: {kind: tiles, color2: '#89988f', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [16.2, 0.0]
  - - [6.85, 2.43]
    - [7.42, 2.43]
  - - [8.35, 2.43]
    - [9.88, 2.43]
  - - [10.74, 2.43]
    - [12.28, 2.43]
  - - [12.28, 2.53]
    - [13.21, 2.53]
  - - [14.04, 2.53]
    - [16.2, 2.53]
  - - [4.23, 3.38]
    - [6.85, 3.38]
  - - [0.0, 4.78]
    - [2.87, 4.78]
  - - [6.85, 5.0]
    - [10.51, 5.0]
  - - [11.42, 5.0]
    - [14.74, 5.0]
  - - [15.66, 5.0]
    - [16.2, 5.0]
  - - [0.0, 7.31]
    - [0.44, 7.31]
  - - [1.29, 7.31]
    - [6.85, 7.31]
  - - [11.78, 8.01]
    - [13.02, 8.01]
  - - [13.85, 8.01]
    - [16.2, 8.01]
  - - [6.85, 8.27]
    - [11.78, 8.27]
  - - [0.0, 8.64]
    - [1.98, 8.64]
  - - [2.95, 8.64]
    - [4.81, 8.64]
  - - [5.75, 8.64]
    - [6.85, 8.64]
  - - [0.0, 11.1]
    - [16.2, 11.1]
  - - [0.0, 0.0]
    - [0.0, 11.1]
  - - [2.87, 0.0]
    - [2.87, 1.73]
  - - [2.87, 2.64]
    - [2.87, 6.02]
  - - [2.87, 6.99]
    - [2.87, 7.31]
  - - [4.04, 8.64]
    - [4.04, 11.1]
  - - [4.23, 0.0]
    - [4.23, 1.41]
  - - [4.23, 2.24]
    - [4.23, 5.24]
  - - [4.23, 6.11]
    - [4.23, 7.31]
  - - [6.85, 0.0]
    - [6.85, 0.65]
  - - [6.85, 1.63]
    - [6.85, 5.47]
  - - [6.85, 6.29]
    - [6.85, 11.1]
  - - [9.28, 8.27]
    - [9.28, 8.66]
  - - [9.28, 9.66]
    - [9.28, 11.1]
  - - [9.31, 0.0]
    - [9.31, 0.31]
  - - [9.31, 1.22]
    - [9.31, 2.43]
  - - [9.32, 5.0]
    - [9.32, 5.47]
  - - [9.32, 6.44]
    - [9.32, 8.27]
  - - [9.35, 2.43]
    - [9.35, 5.0]
  - - [11.78, 5.0]
    - [11.78, 8.98]
  - - [11.78, 9.79]
    - [11.78, 11.1]
  - - [12.28, 0.0]
    - [12.28, 3.23]
  - - [12.28, 4.21]
    - [12.28, 5.0]
  - - [16.2, 0.0]
    - [16.2, 11.1]
  obstacles:
  - shape: box
    center: [15.91, 10.04]
    size: [1.55, 0.37, 1.97]
    yaw_deg: 89.5
    color: '#27ae60'
  - shape: cylinder
    center: [13.69, 10.31]
    radius: 0.23
    height: 0.43
    color: '#2e4a62'
  - shape: cylinder
    center: [12.68, 5.95]
    radius: 0.22
    height: 0.53
    color: '#8e44ad'
  - shape: box
    center: [12.13, 7.13]
    size: [0.86, 0.5, 1.32]
    yaw_deg: 92.9
    color: '#2e4a62'
  - shape: box
    center: [9.66, 10.53]
    size: [0.8, 0.55, 1.26]
    yaw_deg: 88.0
    color: '#ecf0f1'
  - shape: box
    center: [10.59, 9.37]
    size: [0.5, 0.47, 0.86]
    yaw_deg: 171.9
    color: '#16a085'
  - shape: box
    center: [7.83, 9.79]
    size: [1.0, 0.84, 0.76]
    yaw_deg: 135.4
    color: '#f1c40f'
  - shape: box
    center: [10.57, 7.24]
    size: [1.55, 0.61, 0.75]
    yaw_deg: 5.0
    color: '#34495e'
  - shape: cylinder
    center: [8.16, 7.34]
    radius: 0.21
    height: 0.63
    color: '#16a085'
  - shape: cylinder
    center: [14.03, 0.67]
    radius: 0.24
    height: 0.63
    color: '#ecf0f1'
  - shape: box
    center: [12.95, 1.25]
    size: [0.46, 0.53, 0.92]
    yaw_deg: 79.9
    color: '#ecf0f1'
  - shape: cylinder
    center: [15.83, 0.86]
    radius: 0.17
    height: 1.11
    color: '#27ae60'
  - shape: box
    center: [10.03, 3.72]
    size: [0.89, 0.64, 0.75]
    yaw_deg: 168.6
    color: '#16a085'
  - shape: cylinder
    center: [7.22, 3.57]
    radius: 0.18
    height: 0.55
    color: '#16a085'
  - shape: cylinder
    center: [8.63, 1.59]
    radius: 0.19
    height: 0.7
    color: '#f1c40f'
  - shape: box
    center: [1.35, 10.58]
    size: [2.17, 0.82, 0.75]
    yaw_deg: 0.7
    color: '#8e44ad'
  - shape: cylinder
    center: [3.61, 10.38]
    radius: 0.24
    height: 0.68
    color: '#27ae60'
  - shape: cylinder
    center: [3.41, 3.33]
    radius: 0.24
    height: 0.64
    color: '#27ae60'
  - shape: cylinder
    center: [5.06, 6.72]
    radius: 0.23
    height: 0.57
    color: '#c0392b'
  - shape: cylinder
    center: [4.95, 4.95]
    radius: 0.21
    height: 0.56
    color: '#16a085'
  - shape: cylinder
    center: [5.2, 0.68]
    radius: 0.24
    height: 0.46
    color: '#34495e'
  - shape: box
    center: [4.9, 3.0]
    size: [1.0, 0.55, 1.18]
    yaw_deg: -2.7
    color: '#34495e'
  - shape: cylinder
    center: [6.24, 3.01]
    radius: 0.15
    height: 0.6
    color: '#2e4a62'
  - shape: box
    center: [1.58, 0.32]
    size: [1.3, 0.42, 1.95]
    yaw_deg: 0.7
    color: '#f1c40f'
  - shape: box
    center: [1.66, 4.45]
    size: [0.67, 0.45, 1.12]
    yaw_deg: 2.1
    color: '#2e4a62'
episodes:
- id: deploy-018/000
  start: [1.78, 5.33]
  start_heading_deg: -15.8
  goal: [1.38, 2.68]
- id: deploy-018/001
  start: [7.23, 4.42]
  start_heading_deg: 18.4
  goal: [0.62, 4.03]
- id: deploy-018/002
  start: [8.72, 7.38]
  start_heading_deg: 45.2
  goal: [3.88, 2.08]
- id: deploy-018/003
  start: [4.62, 10.12]
  start_heading_deg: 25.5
  goal: [10.58, 3.03]
- id: deploy-018/004
  start: [14.83, 10.53]
  start_heading_deg: 84.7
  goal: [10.03, 2.12]
- id: deploy-018/005
  start: [6.33, 1.43]
  start_heading_deg: -126.2
  goal: [9.78, 6.62]
- id: deploy-018/006
  start: [6.48, 5.43]
  start_heading_deg: 149.6
  goal: [1.33, 5.18]
- id: deploy-018/007
  start: [4.62, 9.62]
  start_heading_deg: -173.7
  goal: [3.18, 6.18]
- id: deploy-018/008
  start: [15.33, 2.93]
  start_heading_deg: 148.6
  goal: [5.58, 1.53]
- id: deploy-018/009
  start: [2.48, 3.08]
  start_heading_deg: 131.5
  goal: [10.03, 1.48]
- id: deploy-018/010
  start: [2.27, 8.47]
  start_heading_deg: -82.3
  goal: [1.43, 1.93]
- id: deploy-018/011
  start: [9.88, 9.73]
  start_heading_deg: -136.2
  goal: [10.23, 1.18]
- id: deploy-018/012
  start: [13.98, 5.78]
  start_heading_deg: -86.1
  goal: [5.93, 2.12]
- id: deploy-018/013
  start: [2.68, 10.03]
  start_heading_deg: -168.6
  goal: [5.78, 0.83]
- id: deploy-018/014
  start: [4.53, 9.68]
  start_heading_deg: 67.1
  goal: [0.98, 9.03]
- id: deploy-018/015
  start: [5.23, 5.53]
  start_heading_deg: 44.3
  goal: [9.47, 9.18]
- id: deploy-018/016
  start: [14.83, 8.38]
  start_heading_deg: -155.5
  goal: [11.08, 5.73]
- id: deploy-018/017
  start: [4.78, 9.62]
  start_heading_deg: -75.0
  goal: [9.78, 2.12]
- id: deploy-018/018
  start: [11.03, 6.38]
  start_heading_deg: -130.1
  goal: [12.68, 10.48]
- id: deploy-018/019
  start: [11.43, 9.68]
  start_heading_deg: 164.2
  goal: [12.78, 0.33]
- id: deploy-018/020
  start: [13.08, 8.97]
  start_heading_deg: 37.6
  goal: [2.53, 1.62]
- id: deploy-018/021
  start: [2.33, 2.02]
  start_heading_deg: -157.9
  goal: [12.18, 8.88]
- id: deploy-018/022
  start: [15.28, 10.62]
  start_heading_deg: -101.0
  goal: [11.28, 3.93]
- id: deploy-018/023
  start: [6.33, 9.58]
  start_heading_deg: 83.4
  goal: [10.68, 3.33]
- id: deploy-018/024
  start: [15.12, 4.93]
  start_heading_deg: 170.1
  goal: [2.93, 9.68]
