# generated: askhelp scenarios generate --style val --seed 404 (scene 14)
format: askhelp-scenario/1
name: deploy-014
split: deploy
scene:
  size: [14.4, 12.6]
  wall_height: 2.6
  wall_thickness: 0.15
  floor_color: '#7f8c8d'
  wall_color: '#c4ccd6'
  ceiling_color: '#e9eef2'
  floor_texture: {kind: checker, color2: '#5f6969', scale: 1.0}
  wall_texture: {kind: checker, color2: '#9399a0', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [14.4, 0.0]
  - - [2.78, 2.46]
    - [8.73, 2.46]
  - - [9.97, 2.79]
    - [14.4, 2.79]
  - - [0.0, 3.73]
    - [1.08, 3.73]
  - - [2.07, 3.73]
    - [2.78, 3.73]
  - - [0.0, 4.88]
    - [1.24, 4.88]
  - - [2.16, 4.88]
    - [2.78, 4.88]
  - - [2.78, 5.53]
    - [6.81, 5.53]
  - - [7.73, 5.53]
    - [14.4, 5.53]
  - - [0.0, 7.82]
    - [2.78, 7.82]
  - - [10.36, 8.77]
    - [11.7, 8.77]
  - - [12.57, 8.77]
    - [14.4, 8.77]
  - - [6.32, 8.91]
    - [9.19, 8.91]
  - - [2.78, 9.65]
    - [6.32, 9.65]
  - - [10.36, 9.98]
    - [12.39, 9.98]
  - - [13.2, 9.98]
    - [14.4, 9.98]
  - - [0.0, 12.6]
    - [14.4, 12.6]
  - - [0.0, 0.0]
    - [0.0, 12.6]
  - - [2.78, 0.0]
    - [2.78, 0.62]
  - - [2.78, 1.59]
    - [2.78, 6.03]
  - - [2.78, 6.87]
    - [2.78, 8.34]
  - - [2.78, 9.31]
    - [2.78, 12.6]
  - - [5.26, 2.46]
    - [5.26, 3.82]
  - - [5.26, 4.77]
    - [5.26, 5.53]
  - - [5.48, 0.0]
    - [5.48, 0.31]
  - - [5.48, 1.23]
    - [5.48, 2.46]
  - - [6.32, 5.53]
    - [6.32, 10.2]
  - - [6.32, 11.14]
    - [6.32, 12.6]
  - - [8.73, 0.0]
    - [8.73, 0.92]
  - - [8.73, 1.84]
    - [8.73, 3.5]
  - - [8.73, 4.33]
    - [8.73, 5.53]
  - - [9.19, 5.53]
    - [9.19, 6.34]
  - - [9.19, 7.34]
    - [9.19, 10.32]
  - - [9.19, 11.18]
    - [9.19, 12.6]
  - - [9.97, 0.0]
    - [9.97, 0.76]
  - - [9.97, 1.68]
    - [9.97, 3.9]
  - - [9.97, 4.73]
    - [9.97, 5.53]
  - - [10.36, 5.53]
    - [10.36, 6.1]
  - - [10.36, 7.09]
    - [10.36, 10.64]
  - - [10.36, 11.56]
    - [10.36, 12.6]
  - - [14.4, 0.0]
    - [14.4, 12.6]
  obstacles:
  - shape: cylinder
    center: [9.8, 9.37]
    radius: 0.17
    height: 1.16
    color: '#f1c40f'
  - shape: cylinder
    center: [11.92, 10.85]
    radius: 0.26
    height: 0.57
    color: '#2e4a62'
  - shape: box
    center: [11.82, 6.56]
    size: [1.29, 0.9, 0.73]
    yaw_deg: 175.6
    color: '#f1c40f'
  - shape: box
    center: [13.87, 8.08]
    size: [0.45, 0.46, 0.89]
    yaw_deg: 135.2
    color: '#8e44ad'
  - shape: box
    center: [8.45, 9.24]
    size: [1.0, 0.44, 1.97]
    yaw_deg: 2.0
    color: '#27ae60'
  - shape: cylinder
    center: [7.08, 9.29]
    radius: 0.25
    height: 0.92
    color: '#16a085'
  - shape: box
    center: [7.35, 7.28]
    size: [0.97, 0.94, 0.73]
    yaw_deg: 76.8
    color: '#8e44ad'
  - shape: cylinder
    center: [8.67, 8.01]
    radius: 0.17
    height: 0.6
    color: '#27ae60'
  - shape: box
    center: [4.36, 10.76]
    size: [1.31, 0.89, 0.75]
    yaw_deg: 108.5
    color: '#34495e'
  - shape: cylinder
    center: [3.73, 9.08]
    radius: 0.16
    height: 0.59
    color: '#8e44ad'
  - shape: cylinder
    center: [5.62, 7.82]
    radius: 0.15
    height: 0.95
    color: '#ecf0f1'
  - shape: cylinder
    center: [11.23, 4.0]
    radius: 0.3
    height: 0.68
    color: '#2e4a62'
  - shape: cylinder
    center: [13.59, 4.85]
    radius: 0.28
    height: 0.9
    color: '#f1c40f'
  - shape: box
    center: [4.15, 3.7]
    size: [0.45, 0.55, 0.99]
    yaw_deg: 9.4
    color: '#ecf0f1'
  - shape: box
    center: [4.05, 5.23]
    size: [1.42, 0.39, 1.38]
    yaw_deg: 1.9
    color: '#2e4a62'
  - shape: box
    center: [7.09, 1.31]
    size: [0.55, 0.52, 0.92]
    yaw_deg: 41.3
    color: '#ecf0f1'
  - shape: box
    center: [3.99, 2.08]
    size: [1.16, 0.55, 0.96]
    yaw_deg: 2.9
    color: '#c0392b'
  - shape: box
    center: [0.57, 6.39]
    size: [1.82, 0.93, 0.89]
    yaw_deg: 92.8
    color: '#8e44ad'
  - shape: cylinder
    center: [1.83, 7.45]
    radius: 0.24
    height: 1.19
    color: '#8e44ad'
  - shape: box
    center: [1.59, 0.36]
    size: [0.98, 0.51, 1.14]
    yaw_deg: -1.3
    color: '#2e4a62'
  - shape: box
    center: [0.53, 2.3]
    size: [1.76, 0.84, 0.86]
    yaw_deg: 89.0
    color: '#16a085'
episodes:
- id: deploy-014/000
  start: [12.78, 3.73]
  start_heading_deg: 116.4
  goal: [9.53, 9.83]
- id: deploy-014/001
  start: [1.73, 6.28]
  start_heading_deg: -128.4
  goal: [8.22, 2.78]
- id: deploy-014/002
  start: [11.33, 1.83]
  start_heading_deg: 91.0
  goal: [1.33, 10.68]
- id: deploy-014/003
  start: [13.43, 0.58]
  start_heading_deg: 134.2
  goal: [3.23, 9.08]
- id: deploy-014/004
  start: [10.38, 3.38]
  start_heading_deg: -2.8
  goal: [2.27, 8.47]
- id: deploy-014/005
  start: [4.62, 1.58]
  start_heading_deg: 84.9
  goal: [2.12, 5.73]
- id: deploy-014/006
  start: [10.58, 3.93]
  start_heading_deg: -153.3
  goal: [1.33, 8.68]
- id: deploy-014/007
  start: [12.48, 4.23]
  start_heading_deg: 87.9
  goal: [13.78, 2.38]
- id: deploy-014/008
  start: [1.78, 1.58]
  start_heading_deg: -169.7
  goal: [12.38, 4.58]
- id: deploy-014/009
  start: [11.53, 11.93]
  start_heading_deg: -46.5
  goal: [11.88, 4.73]
- id: deploy-014/010
  start: [1.28, 2.93]
  start_heading_deg: 143.7
  goal: [11.33, 7.43]
- id: deploy-014/011
  start: [0.62, 4.28]
  start_heading_deg: -52.8
  goal: [5.88, 3.78]
- id: deploy-014/012
  start: [11.33, 1.12]
  start_heading_deg: 135.6
  goal: [4.73, 6.58]
- id: deploy-014/013
  start: [12.43, 1.33]
  start_heading_deg: -154.8
  goal: [4.93, 7.88]
- id: deploy-014/014
  start: [0.93, 8.43]
  start_heading_deg: -102.4
  goal: [1.83, 3.43]
- id: deploy-014/015
  start: [13.48, 0.73]
  start_heading_deg: 164.0
  goal: [13.78, 9.33]
- id: deploy-014/016
  start: [3.93, 2.83]
  start_heading_deg: 17.8
  goal: [6.03, 3.53]
- id: deploy-014/017
  start: [10.38, 0.38]
  start_heading_deg: 113.0
  goal: [7.12, 11.03]
- id: deploy-014/018
  start: [5.78, 6.48]
  start_heading_deg: 2.8
  goal: [12.78, 1.23]
- id: deploy-014/019
  start: [11.62, 1.62]
  start_heading_deg: 117.1
  goal: [13.28, 7.28]
- id: deploy-014/020
  start: [9.28, 0.48]
  start_heading_deg: -117.7
  goal: [1.33, 5.83]
- id: deploy-014/021
  start: [11.83, 3.33]
  start_heading_deg: -75.7
  goal: [5.38, 6.93]
- id: deploy-014/022
  start: [11.83, 9.53]
  start_heading_deg: 34.2
  goal: [9.28, 2.18]
- id: deploy-014/023
  start: [12.38, 1.73]
  start_heading_deg: -74.6
  goal: [4.03, 7.83]
- id: deploy-014/024
  start: [1.58, 6.33]
  start_heading_deg: -54.6
  goal: [3.48, 4.67]
