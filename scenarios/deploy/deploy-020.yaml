# generated: askhelp scenarios generate --style val --seed 404 (scene 20)
format: askhelp-scenario/1
name: deploy-020
split: deploy
scene:
  size: [15.6, 11.1]
  wall_height: 2.6
  wall_thickness: 0.15
  floor_color: '#c9c9c9'
  wall_color: '#c4ccd6'
  ceiling_color: '#fafafa'
  floor_texture: {kind: tiles, color2: '#969696', scale: 1.0}
  walls:
  - - [0.0, 0.0]
    - [15.6, 0.0]
  - - [0.0, 2.45]
    - [3.95, 2.45]
  - - [3.95, 3.11]
    - [5.17, 3.11]
  - - [6.02, 3.11]
    - [6.46, 3.11]
  - - [6.46, 4.52]
    - [7.86, 4.52]
  - - [8.67, 4.52]
    - [13.82, 4.52]
  - - [14.66, 4.52]
    - [15.6, 4.52]
  - - [0.0, 5.8]
    - [2.14, 5.8]
  - - [3.05, 5.8]
    - [4.61, 5.8]
  - - [5.93, 5.8]
    - [6.46, 5.8]
  - - [6.46, 5.92]
    - [7.04, 5.92]
  - - [7.97, 5.92]
    - [10.09, 5.92]
  - - [10.9, 5.92]
    - [13.11, 5.92]
  - - [14.02, 5.92]
    - [15.6, 5.92]
  - - [0.0, 7.15]
    - [0.61, 7.15]
  - - [1.55, 7.15]
    - [3.83, 7.15]
  - - [4.68, 7.15]
    - [6.46, 7.15]
  - - [6.46, 8.45]
    - [7.18, 8.45]
  - - [8.17, 8.45]
    - [12.33, 8.45]
  - - [12.33, 8.51]
    - [15.6, 8.51]
  - - [0.0, 11.1]
    - [15.6, 11.1]
  - - [0.0, 0.0]
    - [0.0, 11.1]
  - - [2.58, 7.15]
    - [2.58, 11.1]
  - - [3.95, 0.0]
    - [3.95, 0.31]
  - - [3.95, 1.75]
    - [3.95, 5.8]
  - - [6.46, 0.0]
    - [6.46, 3.41]
  - - [6.46, 4.22]
    - [6.46, 9.79]
  - - [6.46, 10.61]
    - [6.46, 11.1]
  - - [9.04, 5.92]
    - [9.04, 8.45]
  - - [9.07, 0.0]
    - [9.07, 2.74]
  - - [9.07, 3.58]
    - [9.07, 4.52]
  - - [9.44, 8.45]
    - [9.44, 8.99]
  - - [9.44, 9.88]
    - [9.44, 11.1]
  - - [10.35, 0.0]
    - [10.35, 0.78]
  - - [10.35, 4.1]
    - [10.35, 4.52]
  - - [12.33, 5.92]
    - [12.33, 9.43]
  - - [12.33, 10.33]
    - [12.33, 11.1]
  - - [12.85, 0.0]
    - [12.85, 4.52]
  - - [15.6, 0.0]
    - [15.6, 11.1]
  obstacles:
  - shape: cylinder
    center: [12.17, 5.29]
    radius: 0.28
    height: 1.07
    color: '#16a085'
  - shape: cylinder
    center: [13.24, 9.16]
    radius: 0.26
    height: 0.82
    color: '#c0392b'
  - shape: cylinder
    center: [14.33, 7.31]
    radius: 0.25
    height: 1.0
    color: '#16a085'
  - shape: box
    center: [12.6, 7.64]
    size: [1.04, 0.33, 1.47]
    yaw_deg: 89.3
    color: '#f1c40f'
  - shape: box
    center: [10.83, 10.74]
    size: [0.65, 0.5, 1.2]
    yaw_deg: 3.0
    color: '#f1c40f'
  - shape: box
    center: [10.74, 8.82]
    size: [0.62, 0.54, 1.08]
    yaw_deg: -2.8
    color: '#c0392b'
  - shape: box
    center: [11.32, 6.63]
    size: [0.52, 0.48, 1.0]
    yaw_deg: 136.7
    color: '#16a085'
  - shape: cylinder
    center: [9.6, 0.36]
    radius: 0.24
    height: 0.71
    color: '#34495e'
  - shape: cylinder
    center: [9.81, 1.35]
    radius: 0.19
    height: 0.56
    color: '#16a085'
  - shape: box
    center: [13.82, 1.13]
    size: [1.41, 0.9, 0.72]
    yaw_deg: 113.8
    color: '#2e4a62'
  - shape: cylinder
    center: [11.55, 2.89]
    radius: 0.17
    height: 1.18
    color: '#16a085'
  - shape: cylinder
    center: [10.91, 3.63]
    radius: 0.17
    height: 0.6
    color: '#16a085'
  - shape: box
    center: [8.67, 1.86]
    size: [0.81, 0.59, 1.26]
    yaw_deg: 87.8
    color: '#f1c40f'
  - shape: box
    center: [6.74, 1.67]
    size: [1.53, 0.34, 1.39]
    yaw_deg: 90.2
    color: '#2e4a62'
  - shape: box
    center: [7.69, 3.56]
    size: [0.46, 0.55, 0.93]
    yaw_deg: 161.3
    color: '#ecf0f1'
  - shape: cylinder
    center: [5.87, 6.65]
    radius: 0.23
    height: 0.43
    color: '#f1c40f'
  - shape: box
    center: [3.42, 9.27]
    size: [2.01, 1.46, 0.6]
    yaw_deg: 92.1
    color: '#c0392b'
  - shape: cylinder
    center: [5.13, 7.62]
    radius: 0.19
    height: 0.44
    color: '#34495e'
  - shape: box
    center: [1.47, 10.81]
    size: [0.89, 0.37, 1.43]
    yaw_deg: 1.6
    color: '#2e4a62'
  - shape: cylinder
    center: [1.23, 8.66]
    radius: 0.22
    height: 0.62
    color: '#8e44ad'
  - shape: cylinder
    center: [0.72, 9.48]
    radius: 0.15
    height: 0.48
    color: '#8e44ad'
  - shape: box
    center: [5.34, 0.51]
    size: [0.48, 0.49, 0.88]
    yaw_deg: 162.8
    color: '#16a085'
  - shape: cylinder
    center: [1.85, 3.84]
    radius: 0.19
    height: 0.67
    color: '#f1c40f'
  - shape: cylinder
    center: [1.43, 2.83]
    radius: 0.23
    height: 0.69
    color: '#16a085'
episodes:
- id: deploy-020/000
  start: [0.78, 6.23]
  start_heading_deg: 169.6
  goal: [7.62, 8.53]
- id: deploy-020/001
  start: [10.98, 0.53]
  start_heading_deg: -27.3
  goal: [10.18, 7.43]
- id: deploy-020/002
  start: [7.78, 2.68]
  start_heading_deg: -91.7
  goal: [10.68, 0.98]
- id: deploy-020/003
  start: [5.73, 8.72]
  start_heading_deg: -73.5
  goal: [11.98, 1.18]
- id: deploy-020/004
  start: [15.18, 1.23]
  start_heading_deg: 110.8
  goal: [12.08, 0.78]
- id: deploy-020/005
  start: [10.38, 9.33]
  start_heading_deg: 91.9
  goal: [0.88, 8.97]
- id: deploy-020/006
  start: [3.43, 7.73]
  start_heading_deg: 31.4
  goal: [10.53, 6.62]
- id: deploy-020/007
  start: [1.43, 3.88]
  start_heading_deg: 101.0
  goal: [13.93, 10.12]
- id: deploy-020/008
  start: [7.83, 8.18]
  start_heading_deg: 44.7
  goal: [1.03, 0.73]
- id: deploy-020/009
  start: [0.73, 3.93]
  start_heading_deg: -8.3
  goal: [11.62, 10.73]
- id: deploy-020/010
  start: [10.68, 8.12]
  start_heading_deg: -126.5
  goal: [3.12, 6.33]
- id: deploy-020/011
  start: [14.38, 2.12]
  start_heading_deg: 141.3
  goal: [4.67, 0.78]
- id: deploy-020/012
  start: [11.43, 10.23]
  start_heading_deg: 166.4
  goal: [6.08, 8.83]
- id: deploy-020/013
  start: [14.12, 9.93]
  start_heading_deg: -138.1
  goal: [5.12, 1.53]
- id: deploy-020/014
  start: [10.12, 9.43]
  start_heading_deg: 107.0
  goal: [5.58, 3.23]
- id: deploy-020/015
  start: [14.83, 6.53]
  start_heading_deg: 168.0
  goal: [0.88, 3.03]
- id: deploy-020/016
  start: [1.18, 10.33]
  start_heading_deg: 160.7
  goal: [11.98, 9.53]
- id: deploy-020/017
  start: [0.98, 4.73]
  start_heading_deg: -25.7
  goal: [14.23, 7.93]
- id: deploy-020/018
  start: [3.43, 3.62]
  start_heading_deg: -168.5
  goal: [12.18, 9.93]
- id: deploy-020/019
  start: [8.22, 9.62]
  start_heading_deg: 152.4
  goal: [9.88, 10.62]
- id: deploy-020/020
  start: [3.48, 5.38]
  start_heading_deg: -147.6
  goal: [5.58, 2.58]
- id: deploy-020/021
  start: [7.33, 7.23]
  start_heading_deg: -146.8
  goal: [14.68, 9.22]
- id: deploy-020/022
  start: [14.08, 8.18]
  start_heading_deg: 23.3
  goal: [15.08, 8.97]
- id: deploy-020/023
  start: [13.18, 7.88]
  start_heading_deg: 173.2
  goal: [5.23, 6.18]
- id: deploy-020/024
  start: [11.78, 10.48]
  start_heading_deg: 150.2
  goal: [8.68, 3.93]
