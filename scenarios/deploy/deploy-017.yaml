# generated: askhelp scenarios generate --style val --seed 404 (scene 17)
format: askhelp-scenario/1
name: deploy-017
split: deploy
scene:
  size: [14.9, 10.4]
  wall_height: 2.6
  wall_thickness: 0.15
  floor_color: '#b0b7a4'
  wall_color: '#8fa6b2'
  ceiling_color: '#e9eef2'
  floor_texture: {kind: checker, color2: '#84897b', scale: 1.0}
  wall_texture: {kind: stripes, color2: '#6b7c85', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [14.9, 0.0]
  - - [5.48, 4.41]
    - [6.32, 4.41]
  - - [7.32, 4.41]
    - [12.37, 4.41]
  - - [13.34, 4.41]
    - [14.9, 4.41]
  - - [0.0, 4.47]
    - [3.29, 4.47]
  - - [4.13, 4.47]
    - [5.48, 4.47]
  - - [5.48, 6.88]
    - [10.59, 6.88]
  - - [0.0, 7.16]
    - [0.95, 7.16]
  - - [1.94, 7.16]
    - [5.48, 7.16]
  - - [11.93, 7.57]
    - [14.9, 7.57]
  - - [0.0, 10.4]
    - [14.9, 10.4]
  - - [0.0, 0.0]
    - [0.0, 10.4]
  - - [2.55, 0.0]
    - [2.55, 0.58]
  - - [2.55, 1.5]
    - [2.55, 4.47]
  - - [2.73, 4.47]
    - [2.73, 7.16]
  - - [2.99, 7.16]
    - [2.99, 8.36]
  - - [2.99, 9.34]
    - [2.99, 10.4]
  - - [5.48, 0.0]
    - [5.48, 2.46]
  - - [5.48, 3.41]
    - [5.48, 7.69]
  - - [5.48, 8.66]
    - [5.48, 10.4]
  - - [7.89, 6.88]
    - [7.89, 7.36]
  - - [7.89, 8.19]
    - [7.89, 10.4]
  - - [8.27, 0.0]
    - [8.27, 4.41]
  - - [10.59, 4.41]
    - [10.59, 5.64]
  - - [10.59, 6.56]
    - [10.59, 8.45]
  - - [10.59, 9.44]
    - [10.59, 10.4]
  - - [10.97, 0.0]
    - [10.97, 2.53]
  - - [10.97, 3.52]
    - [10.97, 4.41]
  - - [11.93, 4.41]
    - [11.93, 5.54]
  - - [11.93, 6.41]
    - [11.93, 8.39]
  - - [11.93, 9.32]
    - [11.93, 10.4]
  - - [14.9, 0.0]
    - [14.9, 10.4]
  obstacles:
  - shape: box
    center: [13.85, 8.08]
    size: [1.7, 0.8, 0.78]
    yaw_deg: 0.2
    color: '#34495e'
  - shape: cylinder
    center: [14.16, 9.73]
    radius: 0.27
    height: 0.8
    color: '#f1c40f'
  - shape: box
    center: [14.49, 5.56]
    size: [0.72, 0.6, 1.31]
    yaw_deg: 91.4
    color: '#2e4a62'
  - shape: cylinder
    center: [13.14, 6.59]
    radius: 0.27
    height: 0.99
    color: '#27ae60'
  - shape: cylinder
    center: [8.37, 9.14]
    radius: 0.17
    height: 0.42
    color: '#8e44ad'
  - shape: box
    center: [6.46, 9.99]
    size: [0.77, 0.6, 1.23]
    yaw_deg: -2.9
    color: '#8e44ad'
  - shape: box
    center: [6.5, 7.24]
    size: [0.97, 0.5, 1.34]
    yaw_deg: 0.0
    color: '#34495e'
  - shape: box
    center: [6.69, 8.76]
    size: [0.51, 0.52, 0.95]
    yaw_deg: 83.3
    color: '#34495e'
  - shape: cylinder
    center: [9.15, 4.81]
    radius: 0.21
    height: 0.67
    color: '#ecf0f1'
  - shape: cylinder
    center: [8.86, 6.17]
    radius: 0.21
    height: 0.46
    color: '#c0392b'
  - shape: cylinder
    center: [7.23, 5.84]
    radius: 0.16
    height: 0.41
    color: '#c0392b'
  - shape: box
    center: [13.54, 0.86]
    size: [0.54, 0.55, 0.89]
    yaw_deg: 106.8
    color: '#16a085'
  - shape: box
    center: [13.08, 2.81]
    size: [0.54, 0.48, 0.88]
    yaw_deg: 44.6
    color: '#8e44ad'
  - shape: cylinder
    center: [11.3, 1.23]
    radius: 0.19
    height: 0.59
    color: '#34495e'
  - shape: cylinder
    center: [14.34, 4.1]
    radius: 0.17
    height: 0.83
    color: '#27ae60'
  - shape: box
    center: [8.88, 1.1]
    size: [1.98, 1.02, 0.53]
    yaw_deg: 87.5
    color: '#ecf0f1'
  - shape: cylinder
    center: [7.43, 3.3]
    radius: 0.21
    height: 0.61
    color: '#ecf0f1'
  - shape: box
    center: [6.83, 1.34]
    size: [1.43, 0.65, 0.74]
    yaw_deg: 99.1
    color: '#16a085'
  - shape: cylinder
    center: [6.62, 2.81]
    radius: 0.24
    height: 0.78
    color: '#f1c40f'
  - shape: cylinder
    center: [5.79, 4.13]
    radius: 0.17
    height: 0.58
    color: '#ecf0f1'
  - shape: cylinder
    center: [4.18, 7.58]
    radius: 0.16
    height: 1.14
    color: '#f1c40f'
  - shape: box
    center: [1.81, 10.14]
    size: [1.49, 0.31, 1.3]
    yaw_deg: -1.0
    color: '#c0392b'
  - shape: box
    center: [1.45, 8.61]
    size: [1.24, 0.91, 0.72]
    yaw_deg: 78.8
    color: '#8e44ad'
  - shape: cylinder
    center: [0.51, 6.49]
    radius: 0.28
    height: 0.72
    color: '#8e44ad'
  - shape: box
    center: [3.49, 3.08]
    size: [0.85, 0.79, 0.75]
    yaw_deg: 32.5
    color: '#2e4a62'
  - shape: box
    center: [4.36, 0.77]
    size: [2.01, 1.33, 0.59]
    yaw_deg: 1.6
    color: '#34495e'
  - shape: box
    center: [1.18, 3.84]
    size: [2.05, 1.04, 0.52]
    yaw_deg: 1.2
    color: '#34495e'
  - shape: box
    center: [1.03, 0.29]
    size: [1.32, 0.37, 1.35]
    yaw_deg: 1.3
    color: '#8e44ad'
episodes:
- id: deploy-017/000
  start: [9.33, 3.48]
  start_heading_deg: -118.5
  goal: [12.48, 1.78]
- id: deploy-017/001
  start: [8.62, 3.68]
  start_heading_deg: 171.5
  goal: [13.18, 9.93]
- id: deploy-017/002
  start: [2.18, 2.53]
  start_heading_deg: 103.3
  goal: [3.62, 5.12]
- id: deploy-017/003
  start: [3.58, 5.12]
  start_heading_deg: -51.9
  goal: [10.48, 3.12]
- id: deploy-017/004
  start: [10.98, 10.03]
  start_heading_deg: -144.4
  goal: [8.58, 2.68]
- id: deploy-017/005
  start: [7.58, 1.28]
  start_heading_deg: -83.7
  goal: [12.18, 2.68]
- id: deploy-017/006
  start: [13.83, 3.98]
  start_heading_deg: -144.8
  goal: [13.48, 9.22]
- id: deploy-017/007
  start: [11.33, 7.58]
  start_heading_deg: -78.3
  goal: [3.98, 9.62]
- id: deploy-017/008
  start: [7.62, 7.78]
  start_heading_deg: 65.6
  goal: [0.78, 5.03]
- id: deploy-017/009
  start: [9.58, 2.83]
  start_heading_deg: -40.5
  goal: [13.43, 9.88]
- id: deploy-017/010
  start: [9.58, 6.18]
  start_heading_deg: 163.1
  goal: [0.43, 4.93]
- id: deploy-017/011
  start: [6.73, 5.48]
  start_heading_deg: 103.4
  goal: [13.73, 9.22]
- id: deploy-017/012
  start: [5.83, 9.33]
  start_heading_deg: 159.7
  goal: [11.83, 2.08]
- id: deploy-017/013
  start: [13.78, 9.08]
  start_heading_deg: -134.0
  goal: [0.73, 2.02]
- id: deploy-017/014
  start: [11.38, 6.93]
  start_heading_deg: 97.4
  goal: [4.78, 4.93]
- id: deploy-017/015
  start: [9.62, 3.03]
  start_heading_deg: 141.9
  goal: [1.68, 7.58]
- id: deploy-017/016
  start: [4.67, 2.02]
  start_heading_deg: 0.4
  goal: [11.48, 2.23]
- id: deploy-017/017
  start: [7.53, 6.38]
  start_heading_deg: 160.3
  goal: [12.43, 1.68]
- id: deploy-017/018
  start: [2.88, 1.12]
  start_heading_deg: -54.6
  goal: [14.38, 2.38]
- id: deploy-017/019
  start: [6.73, 4.62]
  start_heading_deg: 121.2
  goal: [0.88, 7.83]
- id: deploy-017/020
  start: [9.58, 5.12]
  start_heading_deg: 163.1
  goal: [1.83, 2.18]
- id: deploy-017/021
  start: [11.93, 2.83]
  start_heading_deg: -57.7
  goal: [6.58, 8.18]
- id: deploy-017/022
  start: [1.78, 1.58]
  start_heading_deg: 41.3
  goal: [7.68, 0.53]
- id: deploy-017/023
  start: [1.43, 6.12]
  start_heading_deg: 73.0
  goal: [12.23, 6.12]
- id: deploy-017/024
  start: [4.53, 8.22]
  start_heading_deg: 137.7
  goal: [14.33, 3.28]
