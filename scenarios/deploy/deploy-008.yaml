# generated: askhelp scenarios generate --style val --seed 404 (scene 8)
format: askhelp-scenario/1
name: deploy-008
split: deploy
scene:
  size: [16.6, 9.0]
  wall_height: 2.6
  wall_thickness: 0.15
  floor_color: '#9aa5ad'
  wall_color: '#b7cbbf'
  ceiling_color: '#fafafa'
  floor_texture: {kind: checker, color2: '#737b81', scale: 1.0}
  wall_texture: {kind: checker, color2: '#89988f', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [16.6, 0.0]
  - - [3.04, 2.48]
    - [4.09, 2.48]
  - - [4.99, 2.48]
    - [5.59, 2.48]
  - - [5.59, 2.58]
    - [6.3, 2.58]
  - - [8.32, 2.58]
    - [9.37, 2.58]
  - - [9.37, 2.67]
    - [12.92, 2.67]
  - - [14.1, 2.89]
    - [16.6, 2.89]
  - - [0.0, 4.22]
    - [1.29, 4.22]
  - - [2.22, 4.22]
    - [3.04, 4.22]
  - - [3.04, 5.21]
    - [12.92, 5.21]
  - - [14.1, 5.42]
    - [16.6, 5.42]
  - - [0.0, 9.0]
    - [16.6, 9.0]
  - - [0.0, 0.0]
    - [0.0, 9.0]
  - - [3.04, 0.0]
    - [3.04, 2.92]
  - - [3.04, 3.91]
    - [3.04, 9.0]
  - - [5.59, 0.0]
    - [5.59, 0.35]
  - - [5.59, 1.27]
    - [5.59, 5.21]
  - - [6.37, 5.21]
    - [6.37, 5.68]
  - - [6.37, 6.5]
    - [6.37, 9.0]
  - - [7.55, 5.21]
    - [7.55, 6.5]
  - - [7.55, 7.43]
    - [7.55, 9.0]
  - - [9.37, 0.0]
    - [9.37, 3.42]
  - - [9.37, 4.31]
    - [9.37, 5.21]
  - - [10.28, 5.21]
    - [10.28, 6.06]
  - - [10.28, 7.04]
    - [10.28, 9.0]
  - - [12.92, 0.0]
    - [12.92, 0.85]
  - - [12.92, 1.77]
    - [12.92, 3.76]
  - - [12.92, 4.65]
    - [12.92, 5.91]
  - - [12.92, 6.86]
    - [12.92, 9.0]
  - - [14.1, 0.0]
    - [14.1, 1.53]
  - - [14.1, 2.36]
    - [14.1, 3.68]
  - - [14.1, 4.63]
    - [14.1, 7.4]
  - - [14.1, 8.32]
    - [14.1, 9.0]
  - - [16.6, 0.0]
    - [16.6, 9.0]
  obstacles:
  - shape: cylinder
    center: [13.38, 5.25]
    radius: 0.16
    height: 0.72
    color: '#2e4a62'
  - shape: cylinder
    center: [15.67, 8.67]
    radius: 0.17
    height: 1.13
    color: '#2e4a62'
  - shape: cylinder
    center: [16.07, 7.61]
    radius: 0.21
    height: 0.8
    color: '#f1c40f'
  - shape: box
    center: [14.48, 0.55]
    size: [0.68, 0.55, 1.22]
    yaw_deg: 92.8
    color: '#ecf0f1'
  - shape: cylinder
    center: [9.36, 8.22]
    radius: 0.17
    height: 0.68
    color: '#ecf0f1'
  - shape: box
    center: [8.39, 8.01]
    size: [0.5, 0.46, 0.87]
    yaw_deg: 33.3
    color: '#8e44ad'
  - shape: box
    center: [8.35, 5.96]
    size: [0.53, 0.46, 0.99]
    yaw_deg: 46.3
    color: '#8e44ad'
  - shape: cylinder
    center: [4.13, 5.54]
    radius: 0.17
    height: 0.43
    color: '#34495e'
  - shape: box
    center: [5.11, 7.48]
    size: [1.24, 0.67, 0.77]
    yaw_deg: 57.8
    color: '#ecf0f1'
  - shape: cylinder
    center: [11.61, 3.85]
    radius: 0.19
    height: 0.99
    color: '#27ae60'
  - shape: box
    center: [12.37, 3.0]
    size: [0.75, 0.45, 1.22]
    yaw_deg: 2.9
    color: '#27ae60'
  - shape: cylinder
    center: [11.23, 2.23]
    radius: 0.21
    height: 0.51
    color: '#8e44ad'
  - shape: cylinder
    center: [10.77, 0.79]
    radius: 0.23
    height: 0.82
    color: '#f1c40f'
  - shape: cylinder
    center: [7.9, 3.93]
    radius: 0.2
    height: 1.04
    color: '#34495e'
  - shape: box
    center: [7.8, 0.39]
    size: [1.11, 0.56, 1.07]
    yaw_deg: -0.4
    color: '#34495e'
  - shape: box
    center: [8.28, 1.69]
    size: [0.53, 0.51, 0.97]
    yaw_deg: 116.0
    color: '#27ae60'
  - shape: box
    center: [4.12, 1.21]
    size: [1.13, 0.82, 0.76]
    yaw_deg: 159.7
    color: '#2e4a62'
  - shape: box
    center: [2.66, 5.42]
    size: [1.14, 0.56, 0.96]
    yaw_deg: 91.5
    color: '#c0392b'
  - shape: box
    center: [0.79, 7.34]
    size: [2.06, 1.37, 0.55]
    yaw_deg: 88.1
    color: '#ecf0f1'
  - shape: cylinder
    center: [1.16, 5.3]
    radius: 0.17
    height: 1.15
    color: '#c0392b'
  - shape: cylinder
    center: [0.52, 3.59]
    radius: 0.25
    height: 0.51
    color: '#34495e'
  - shape: box
    center: [1.88, 0.74]
    size: [1.97, 1.27, 0.62]
    yaw_deg: -2.5
    color: '#f1c40f'
  - shape: box
    center: [2.16, 2.56]
    size: [0.5, 0.52, 0.95]
    yaw_deg: 96.6
    color: '#2e4a62'
episodes:
- id: deploy-008/000
  start: [8.68, 3.62]
  start_heading_deg: 54.3
  goal: [2.73, 6.88]
- id: deploy-008/001
  start: [3.62, 3.03]
  start_heading_deg: 73.8
  goal: [7.03, 4.33]
- id: deploy-008/002
  start: [10.93, 6.48]
  start_heading_deg: -114.1
  goal: [11.83, 4.38]
- id: deploy-008/003
  start: [6.28, 4.73]
  start_heading_deg: -130.4
  goal: [0.83, 1.78]
- id: deploy-008/004
  start: [1.43, 4.88]
  start_heading_deg: -54.7
  goal: [10.33, 1.62]
- id: deploy-008/005
  start: [11.83, 6.12]
  start_heading_deg: 147.4
  goal: [1.62, 1.83]
- id: deploy-008/006
  start: [7.93, 7.28]
  start_heading_deg: -27.4
  goal: [16.12, 1.23]
- id: deploy-008/007
  start: [15.23, 1.68]
  start_heading_deg: 74.8
  goal: [13.78, 6.83]
- id: deploy-008/008
  start: [15.08, 3.73]
  start_heading_deg: 173.1
  goal: [4.53, 1.98]
- id: deploy-008/009
  start: [12.33, 2.18]
  start_heading_deg: 51.5
  goal: [3.58, 6.93]
- id: deploy-008/010
  start: [11.43, 6.83]
  start_heading_deg: 136.4
  goal: [3.98, 8.62]
- id: deploy-008/011
  start: [12.12, 5.78]
  start_heading_deg: -22.4
  goal: [10.03, 2.08]
- id: deploy-008/012
  start: [6.33, 1.83]
  start_heading_deg: 57.4
  goal: [10.73, 1.83]
- id: deploy-008/013
  start: [9.03, 1.38]
  start_heading_deg: -124.3
  goal: [15.98, 4.73]
- id: deploy-008/014
  start: [6.43, 1.73]
  start_heading_deg: 105.5
  goal: [5.48, 8.38]
- id: deploy-008/015
  start: [4.98, 0.53]
  start_heading_deg: 22.9
  goal: [5.98, 3.38]
- id: deploy-008/016
  start: [8.78, 7.53]
  start_heading_deg: -32.6
  goal: [16.07, 4.98]
- id: deploy-008/017
  start: [6.88, 0.33]
  start_heading_deg: -46.4
  goal: [2.73, 8.43]
- id: deploy-008/018
  start: [10.58, 3.38]
  start_heading_deg: -69.6
  goal: [0.68, 2.53]
- id: deploy-008/019
  start: [2.33, 3.88]
  start_heading_deg: 155.7
  goal: [15.53, 3.98]
- id: deploy-008/020
  start: [7.38, 1.18]
  start_heading_deg: -21.6
  goal: [9.08, 7.62]
- id: deploy-008/021
  start: [8.43, 7.08]
  start_heading_deg: 144.3
  goal: [8.62, 4.48]
- id: deploy-008/022
  start: [6.88, 2.48]
  start_heading_deg: -48.7
  goal: [12.88, 1.33]
- id: deploy-008/023
  start: [15.18, 4.62]
  start_heading_deg: 49.1
  goal: [2.18, 7.98]
- id: deploy-008/024
  start: [12.23, 7.08]
  start_heading_deg: 49.7
  goal: [0.53, 2.27]
