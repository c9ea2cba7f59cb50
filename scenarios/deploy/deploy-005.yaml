# generated: askhelp scenarios generate --style val --seed 404 (scene 5)
format: askhelp-scenario/1
name: deploy-005
split: deploy
scene:
  size: [13.4, 11.5]
  wall_height: 2.6
  wall_thickness: 0.15
  floor_color: '#c9c9c9'
  wall_color: '#a7b9a5'
  ceiling_color: '#fafafa'
  floor_texture: {kind: tiles, color2: '#969696', scale: 1.0}
  wall_texture: {kind: stripes, color2: '#7d8a7b', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [13.4, 0.0]
  - - [0.0, 3.32]
    - [7.58, 3.32]
  - - [8.86, 4.53]
    - [13.4, 4.53]
  - - [0.0, 6.61]
    - [2.76, 6.61]
  - - [4.02, 6.83]
    - [7.58, 6.83]
  - - [8.86, 8.4]
    - [10.8, 8.4]
  - - [11.73, 8.4]
    - [13.4, 8.4]
  - - [0.0, 9.1]
    - [2.76, 9.1]
  - - [0.0, 11.5]
    - [13.4, 11.5]
  - - [0.0, 0.0]
    - [0.0, 11.5]
  - - [2.76, 3.32]
    - [2.76, 5.41]
  - - [2.76, 6.27]
    - [2.76, 7.09]
  - - [2.76, 8.01]
    - [2.76, 9.84]
  - - [2.76, 10.81]
    - [2.76, 11.5]
  - - [3.19, 0.0]
    - [3.19, 1.1]
  - - [3.19, 1.98]
    - [3.19, 3.32]
  - - [4.02, 3.32]
    - [4.02, 5.31]
  - - [4.02, 6.17]
    - [4.02, 8.12]
  - - [4.02, 10.99]
    - [4.02, 11.5]
  - - [7.58, 0.0]
    - [7.58, 1.12]
  - - [7.58, 2.06]
    - [7.58, 5.48]
  - - [7.58, 6.33]
    - [7.58, 7.97]
  - - [7.58, 8.85]
    - [7.58, 11.5]
  - - [8.86, 0.0]
    - [8.86, 3.0]
  - - [8.86, 3.99]
    - [8.86, 7.01]
  - - [8.86, 7.99]
    - [8.86, 9.58]
  - - [8.86, 10.43]
    - [8.86, 11.5]
  - - [13.4, 0.0]
    - [13.4, 11.5]
  obstacles:
  - shape: cylinder
    center: [8.04, 4.93]
    radius: 0.23
    height: 0.44
    color: '#f1c40f'
  - shape: box
    center: [12.15, 9.48]
    size: [0.82, 0.64, 0.77]
    yaw_deg: 3.6
    color: '#34495e'
  - shape: box
    center: [13.06, 10.9]
    size: [0.61, 0.46, 1.06]
    yaw_deg: 88.3
    color: '#16a085'
  - shape: box
    center: [12.54, 6.26]
    size: [0.46, 0.52, 0.87]
    yaw_deg: 82.1
    color: '#f1c40f'
  - shape: cylinder
    center: [12.09, 2.44]
    radius: 0.15
    height: 0.46
    color: '#c0392b'
  - shape: box
    center: [10.15, 4.18]
    size: [1.05, 0.49, 0.96]
    yaw_deg: -2.4
    color: '#34495e'
  - shape: box
    center: [6.38, 7.23]
    size: [1.2, 0.58, 1.26]
    yaw_deg: 1.6
    color: '#2e4a62'
  - shape: box
    center: [4.36, 10.8]
    size: [0.75, 0.47, 1.07]
    yaw_deg: 89.8
    color: '#8e44ad'
  - shape: box
    center: [7.23, 10.75]
    size: [0.64, 0.48, 1.1]
    yaw_deg: 92.4
    color: '#2e4a62'
  - shape: box
    center: [5.08, 3.96]
    size: [0.45, 0.54, 0.96]
    yaw_deg: 162.0
    color: '#27ae60'
  - shape: cylinder
    center: [6.7, 5.25]
    radius: 0.16
    height: 0.47
    color: '#8e44ad'
  - shape: cylinder
    center: [0.69, 5.99]
    radius: 0.18
    height: 0.51
    color: '#8e44ad'
  - shape: box
    center: [0.31, 4.49]
    size: [1.08, 0.41, 1.53]
    yaw_deg: 88.8
    color: '#2e4a62'
  - shape: cylinder
    center: [2.2, 4.15]
    radius: 0.23
    height: 1.29
    color: '#c0392b'
  - shape: cylinder
    center: [5.24, 0.7]
    radius: 0.22
    height: 0.63
    color: '#2e4a62'
  - shape: box
    center: [5.67, 1.95]
    size: [0.46, 0.53, 0.89]
    yaw_deg: 42.2
    color: '#f1c40f'
  - shape: box
    center: [6.34, 3.02]
    size: [0.88, 0.38, 1.34]
    yaw_deg: 0.1
    color: '#34495e'
episodes:
- id: deploy-005/000
  start: [4.88, 1.03]
  start_heading_deg: 152.2
  goal: [3.18, 3.93]
- id: deploy-005/001
  start: [10.03, 11.18]
  start_heading_deg: -144.2
  goal: [7.08, 9.33]
- id: deploy-005/002
  start: [7.58, 1.43]
  start_heading_deg: -26.9
  goal: [3.48, 8.88]
- id: deploy-005/003
  start: [3.68, 7.83]
  start_heading_deg: 110.9
  goal: [11.23, 8.88]
- id: deploy-005/004
  start: [10.23, 3.62]
  start_heading_deg: -41.7
  goal: [2.33, 2.18]
- id: deploy-005/005
  start: [2.88, 2.23]
  start_heading_deg: 2.1
  goal: [11.18, 1.58]
- id: deploy-005/006
  start: [10.28, 10.23]
  start_heading_deg: -27.5
  goal: [1.53, 1.23]
- id: deploy-005/007
  start: [10.08, 5.68]
  start_heading_deg: -119.5
  goal: [11.78, 3.93]
- id: deploy-005/008
  start: [6.88, 3.83]
  start_heading_deg: -175.4
  goal: [8.47, 5.62]
- id: deploy-005/009
  start: [4.48, 1.68]
  start_heading_deg: 157.4
  goal: [9.73, 10.93]
- id: deploy-005/010
  start: [9.43, 6.18]
  start_heading_deg: 58.2
  goal: [2.48, 1.28]
- id: deploy-005/011
  start: [1.12, 3.93]
  start_heading_deg: 62.9
  goal: [9.43, 7.08]
- id: deploy-005/012
  start: [5.83, 0.93]
  start_heading_deg: 173.0
  goal: [9.28, 8.03]
- id: deploy-005/013
  start: [8.47, 3.12]
  start_heading_deg: -146.2
  goal: [2.27, 0.53]
- id: deploy-005/014
  start: [12.12, 3.53]
  start_heading_deg: -34.4
  goal: [7.23, 4.03]
- id: deploy-005/015
  start: [4.88, 2.53]
  start_heading_deg: 145.2
  goal: [8.28, 9.68]
- id: deploy-005/016
  start: [7.08, 2.02]
  start_heading_deg: 162.3
  goal: [2.53, 10.28]
- id: deploy-005/017
  start: [5.62, 6.18]
  start_heading_deg: -91.6
  goal: [2.23, 10.38]
- id: deploy-005/018
  start: [10.28, 9.12]
  start_heading_deg: 102.7
  goal: [5.38, 8.68]
- id: deploy-005/019
  start: [9.58, 6.12]
  start_heading_deg: 89.1
  goal: [10.88, 9.03]
- id: deploy-005/020
  start: [0.78, 2.12]
  start_heading_deg: -139.5
  goal: [2.33, 7.93]
- id: deploy-005/021
  start: [3.88, 1.03]
  start_heading_deg: -75.6
  goal: [11.48, 8.03]
- id: deploy-005/022
  start: [3.08, 8.18]
  start_heading_deg: 176.8
  goal: [4.58, 1.83]
- id: deploy-005/023
  start: [12.78, 3.58]
  start_heading_deg: 105.8
  goal: [4.93, 5.78]
- id: deploy-005/024
  start: [3.62, 2.88]
  start_heading_deg: 86.6
  goal: [2.08, 10.58]
