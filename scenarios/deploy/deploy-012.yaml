# generated: askhelp scenarios generate --style val --seed 404 (scene 12)
format: askhelp-scenario/1
name: deploy-012
split: deploy
scene:
  size: [12.4, 10.6]
  wall_height: 2.6
  wall_thickness: 0.15
  floor_color: '#b0b7a4'
  wall_color: '#a9c3d1'
  ceiling_color: '#e9eef2'
  floor_texture: {kind: checker, color2: '#84897b', scale: 1.0}
  wall_texture: {kind: tiles, color2: '#7e929c', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [12.4, 0.0]
  - - [6.61, 3.7]
    - [6.93, 3.7]
  - - [7.8, 3.7]
    - [12.4, 3.7]
  - - [0.0, 4.18]
    - [1.4, 4.18]
  - - [2.26, 4.18]
    - [4.27, 4.18]
  - - [5.11, 4.18]
    - [6.61, 4.18]
  - - [6.61, 6.36]
    - [6.99, 6.36]
  - - [7.81, 6.36]
    - [10.89, 6.36]
  - - [11.76, 6.36]
    - [12.4, 6.36]
  - - [0.0, 6.74]
    - [0.61, 6.74]
  - - [1.59, 6.74]
    - [4.75, 6.74]
  - - [5.65, 6.74]
    - [6.61, 6.74]
  - - [6.61, 7.5]
    - [7.16, 7.5]
  - - [8.07, 7.5]
    - [10.18, 7.5]
  - - [12.09, 7.5]
    - [12.4, 7.5]
  - - [0.0, 10.6]
    - [12.4, 10.6]
  - - [0.0, 0.0]
    - [0.0, 10.6]
  - - [2.49, 6.74]
    - [2.49, 8.45]
  - - [2.49, 9.39]
    - [2.49, 10.6]
  - - [2.76, 4.18]
    - [2.76, 4.57]
  - - [2.76, 5.45]
    - [2.76, 6.74]
  - - [3.92, 4.18]
    - [3.92, 4.61]
  - - [3.92, 5.49]
    - [3.92, 6.74]
  - - [3.97, 0.0]
    - [3.97, 2.49]
  - - [3.97, 3.42]
    - [3.97, 4.18]
  - - [6.61, 0.0]
    - [6.61, 5.12]
  - - [6.61, 6.03]
    - [6.61, 9.34]
  - - [6.61, 10.19]
    - [6.61, 10.6]
  - - [9.44, 0.0]
    - [9.44, 0.87]
  - - [9.44, 1.78]
    - [9.44, 3.7]
  - - [9.64, 3.7]
    - [9.64, 6.36]
  - - [9.83, 7.5]
    - [9.83, 10.6]
  - - [12.4, 0.0]
    - [12.4, 10.6]
  obstacles:
  - shape: box
    center: [11.16, 10.33]
    size: [1.46, 0.33, 1.36]
    yaw_deg: -0.7
    color: '#8e44ad'
  - shape: cylinder
    center: [12.06, 9.0]
    radius: 0.2
    height: 0.61
    color: '#27ae60'
  - shape: box
    center: [8.28, 10.29]
    size: [1.12, 0.41, 1.95]
    yaw_deg: 2.9
    color: '#27ae60'
  - shape: cylinder
    center: [9.0, 9.12]
    radius: 0.21
    height: 0.6
    color: '#34495e'
  - shape: box
    center: [11.46, 4.7]
    size: [0.53, 0.48, 0.88]
    yaw_deg: 12.2
    color: '#16a085'
  - shape: cylinder
    center: [11.83, 1.34]
    radius: 0.28
    height: 1.23
    color: '#27ae60'
  - shape: cylinder
    center: [10.5, 1.43]
    radius: 0.24
    height: 0.77
    color: '#c0392b'
  - shape: box
    center: [7.75, 0.29]
    size: [1.77, 0.37, 1.27]
    yaw_deg: 0.3
    color: '#8e44ad'
  - shape: cylinder
    center: [6.15, 8.38]
    radius: 0.19
    height: 0.46
    color: '#c0392b'
  - shape: box
    center: [3.91, 10.08]
    size: [2.08, 0.83, 0.77]
    yaw_deg: -1.2
    color: '#c0392b'
  - shape: cylinder
    center: [4.85, 8.4]
    radius: 0.15
    height: 0.57
    color: '#16a085'
  - shape: box
    center: [0.37, 8.98]
    size: [1.05, 0.53, 1.29]
    yaw_deg: 88.1
    color: '#16a085'
  - shape: cylinder
    center: [1.56, 7.86]
    radius: 0.23
    height: 0.75
    color: '#f1c40f'
  - shape: box
    center: [0.26, 5.24]
    size: [1.77, 0.31, 1.84]
    yaw_deg: 90.9
    color: '#16a085'
  - shape: box
    center: [6.23, 3.11]
    size: [0.99, 0.55, 1.21]
    yaw_deg: 88.5
    color: '#34495e'
  - shape: box
    center: [0.54, 1.21]
    size: [2.02, 0.86, 0.77]
    yaw_deg: 92.9
    color: '#c0392b'
  - shape: box
    center: [3.62, 1.25]
    size: [0.61, 0.48, 1.21]
    yaw_deg: 88.1
    color: '#34495e'
episodes:
- id: deploy-012/000
  start: [8.53, 2.12]
  start_heading_deg: 0.5
  goal: [3.48, 2.08]
- id: deploy-012/001
  start: [7.73, 0.93]
  start_heading_deg: -61.2
  goal: [1.28, 3.48]
- id: deploy-012/002
  start: [7.62, 3.03]
  start_heading_deg: -161.6
  goal: [1.18, 5.18]
- id: deploy-012/003
  start: [5.18, 7.48]
  start_heading_deg: -14.2
  goal: [10.48, 2.38]
- id: deploy-012/004
  start: [4.58, 7.83]
  start_heading_deg: -47.6
  goal: [11.12, 8.28]
- id: deploy-012/005
  start: [5.12, 1.53]
  start_heading_deg: -149.1
  goal: [7.08, 3.08]
- id: deploy-012/006
  start: [7.28, 2.43]
  start_heading_deg: -64.6
  goal: [6.12, 7.08]
- id: deploy-012/007
  start: [10.88, 2.43]
  start_heading_deg: -34.9
  goal: [5.33, 6.38]
- id: deploy-012/008
  start: [2.73, 5.03]
  start_heading_deg: 63.6
  goal: [5.23, 7.28]
- id: deploy-012/009
  start: [4.98, 0.73]
  start_heading_deg: -17.0
  goal: [11.68, 8.43]
- id: deploy-012/010
  start: [1.38, 2.08]
  start_heading_deg: -177.3
  goal: [3.58, 8.88]
- id: deploy-012/011
  start: [1.38, 0.98]
  start_heading_deg: -93.1
  goal: [8.53, 1.73]
- id: deploy-012/012
  start: [11.48, 7.33]
  start_heading_deg: -114.6
  goal: [2.62, 8.88]
- id: deploy-012/013
  start: [3.83, 2.88]
  start_heading_deg: 17.3
  goal: [10.38, 5.73]
- id: deploy-012/014
  start: [8.47, 8.93]
  start_heading_deg: -13.0
  goal: [9.78, 2.93]
- id: deploy-012/015
  start: [4.73, 1.73]
  start_heading_deg: 93.8
  goal: [8.43, 3.12]
- id: deploy-012/016
  start: [7.78, 4.33]
  start_heading_deg: -74.6
  goal: [5.23, 1.43]
- id: deploy-012/017
  start: [3.33, 2.33]
  start_heading_deg: -30.8
  goal: [10.83, 0.88]
- id: deploy-012/018
  start: [9.18, 1.28]
  start_heading_deg: 124.9
  goal: [2.48, 1.03]
- id: deploy-012/019
  start: [6.28, 2.12]
  start_heading_deg: -114.1
  goal: [8.53, 8.18]
- id: deploy-012/020
  start: [5.33, 5.23]
  start_heading_deg: -19.6
  goal: [10.08, 5.83]
- id: deploy-012/021
  start: [7.33, 9.12]
  start_heading_deg: 67.0
  goal: [5.48, 7.48]
- id: deploy-012/022
  start: [10.68, 0.93]
  start_heading_deg: -57.3
  goal: [7.53, 9.78]
- id: deploy-012/023
  start: [10.43, 0.73]
  start_heading_deg: -39.8
  goal: [1.98, 3.58]
- id: deploy-012/024
  start: [10.68, 9.47]
  start_heading_deg: -31.9
  goal: [2.78, 5.08]
