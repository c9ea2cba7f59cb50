# generated: askhelp scenarios generate --style val --seed 404 (scene 21)
format: askhelp-scenario/1
name: deploy-021
split: deploy
scene:
  size: [15.5, 12.1]
  wall_height: 2.6
  wall_thickness: 0.15
  floor_color: '#7f8c8d'
  wall_color: '#8fa6b2'
  ceiling_color: '#e9eef2'
  floor_texture: {kind: tiles, color2: '#5f6969', scale: 1.0}
  wall_texture: {kind: checker, color2: '#6b7c85', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [15.5, 0.0]
  - - [0.0, 3.49]
    - [1.0, 3.49]
  - - [1.9, 3.49]
    - [3.03, 3.49]
  - - [3.96, 3.49]
    - [11.57, 3.49]
  - - [12.7, 3.94]
    - [15.5, 3.94]
  - - [0.0, 6.18]
    - [2.09, 6.18]
  - - [2.95, 6.18]
    - [5.22, 6.18]
  - - [6.19, 6.18]
    - [6.96, 6.18]
  - - [12.7, 7.25]
    - [15.5, 7.25]
  - - [0.0, 7.39]
    - [1.14, 7.39]
  - - [2.08, 7.39]
    - [4.36, 7.39]
  - - [5.17, 7.39]
    - [6.96, 7.39]
  - - [6.96, 7.65]
    - [11.57, 7.65]
  - - [12.7, 9.66]
    - [15.5, 9.66]
  - - [0.0, 12.1]
    - [15.5, 12.1]
  - - [0.0, 0.0]
    - [0.0, 12.1]
  - - [2.43, 7.39]
    - [2.43, 12.1]
  - - [2.56, 0.0]
    - [2.56, 0.31]
  - - [2.56, 2.6]
    - [2.56, 3.49]
  - - [4.33, 3.49]
    - [4.33, 6.18]
  - - [6.96, 3.49]
    - [6.96, 4.51]
  - - [6.96, 5.32]
    - [6.96, 12.1]
  - - [7.19, 0.0]
    - [7.19, 0.82]
  - - [7.19, 1.71]
    - [7.19, 3.49]
  - - [8.53, 0.0]
    - [8.53, 2.01]
  - - [8.53, 2.9]
    - [8.53, 3.49]
  - - [11.57, 0.0]
    - [11.57, 1.08]
  - - [11.57, 2.08]
    - [11.57, 4.41]
  - - [11.57, 5.37]
    - [11.57, 8.36]
  - - [11.57, 9.31]
    - [11.57, 12.1]
  - - [12.7, 0.0]
    - [12.7, 0.91]
  - - [12.7, 1.79]
    - [12.7, 4.62]
  - - [12.7, 5.46]
    - [12.7, 7.79]
  - - [12.7, 8.76]
    - [12.7, 10.26]
  - - [12.7, 11.2]
    - [12.7, 12.1]
  - - [15.5, 0.0]
    - [15.5, 12.1]
  obstacles:
  - shape: box
    center: [14.23, 11.78]
    size: [1.15, 0.42, 1.62]
    yaw_deg: -3.0
    color: '#8e44ad'
  - shape: box
    center: [13.93, 7.91]
    size: [0.52, 0.48, 0.95]
    yaw_deg: 79.4
    color: '#c0392b'
  - shape: box
    center: [15.21, 8.51]
    size: [1.55, 0.37, 1.54]
    yaw_deg: 92.2
    color: '#f1c40f'
  - shape: cylinder
    center: [14.77, 6.36]
    radius: 0.17
    height: 0.45
    color: '#f1c40f'
  - shape: box
    center: [9.56, 11.2]
    size: [2.04, 1.59, 0.59]
    yaw_deg: 0.8
    color: '#ecf0f1'
  - shape: box
    center: [7.34, 9.28]
    size: [0.67, 0.55, 1.08]
    yaw_deg: 92.3
    color: '#27ae60'
  - shape: box
    center: [7.45, 11.73]
    size: [0.76, 0.53, 1.02]
    yaw_deg: 2.9
    color: '#34495e'
  - shape: box
    center: [9.01, 8.04]
    size: [0.75, 0.58, 0.95]
    yaw_deg: -2.4
    color: '#ecf0f1'
  - shape: cylinder
    center: [10.54, 9.23]
    radius: 0.22
    height: 0.49
    color: '#ecf0f1'
  - shape: box
    center: [10.93, 7.38]
    size: [0.85, 0.32, 1.8]
    yaw_deg: -2.4
    color: '#16a085'
  - shape: box
    center: [9.07, 3.79]
    size: [1.22, 0.38, 1.95]
    yaw_deg: -0.9
    color: '#27ae60'
  - shape: cylinder
    center: [9.82, 5.4]
    radius: 0.18
    height: 0.43
    color: '#34495e'
  - shape: cylinder
    center: [0.54, 6.54]
    radius: 0.16
    height: 1.29
    color: '#16a085'
  - shape: box
    center: [3.26, 9.46]
    size: [0.48, 0.47, 1.0]
    yaw_deg: 111.4
    color: '#34495e'
  - shape: cylinder
    center: [6.15, 10.71]
    radius: 0.17
    height: 0.64
    color: '#27ae60'
  - shape: box
    center: [5.05, 9.87]
    size: [0.54, 0.53, 0.87]
    yaw_deg: 110.1
    color: '#34495e'
  - shape: box
    center: [5.87, 8.16]
    size: [0.98, 0.76, 0.76]
    yaw_deg: 46.4
    color: '#34495e'
  - shape: box
    center: [1.26, 11.34]
    size: [2.05, 1.31, 0.51]
    yaw_deg: 2.8
    color: '#34495e'
  - shape: box
    center: [0.91, 8.7]
    size: [0.99, 0.98, 0.74]
    yaw_deg: 104.8
    color: '#8e44ad'
  - shape: cylinder
    center: [3.88, 5.54]
    radius: 0.25
    height: 1.09
    color: '#34495e'
  - shape: cylinder
    center: [9.61, 2.17]
    radius: 0.23
    height: 0.61
    color: '#27ae60'
  - shape: box
    center: [10.68, 3.12]
    size: [0.64, 0.52, 1.22]
    yaw_deg: 1.8
    color: '#c0392b'
  - shape: cylinder
    center: [4.91, 1.65]
    radius: 0.28
    height: 0.86
    color: '#f1c40f'
  - shape: cylinder
    center: [5.91, 1.22]
    radius: 0.24
    height: 0.62
    color: '#34495e'
  - shape: box
    center: [4.21, 0.39]
    size: [1.15, 0.57, 1.24]
    yaw_deg: -0.9
    color: '#2e4a62'
  - shape: cylinder
    center: [1.22, 1.59]
    radius: 0.18
    height: 0.86
    color: '#f1c40f'
  - shape: cylinder
    center: [2.02, 0.54]
    radius: 0.22
    height: 0.49
    color: '#27ae60'
  - shape: box
    center: [0.76, 0.67]
    size: [0.52, 0.47, 0.95]
    yaw_deg: 159.6
    color: '#ecf0f1'
episodes:
- id: deploy-021/000
  start: [1.68, 2.33]
  start_heading_deg: -10.9
  goal: [5.33, 11.53]
- id: deploy-021/001
  start: [4.78, 5.43]
  start_heading_deg: 138.8
  goal: [5.58, 1.78]
- id: deploy-021/002
  start: [9.12, 9.43]
  start_heading_deg: 17.0
  goal: [8.03, 1.62]
- id: deploy-021/003
  start: [3.03, 2.23]
  start_heading_deg: -24.2
  goal: [11.88, 5.23]
- id: deploy-021/004
  start: [10.33, 8.78]
  start_heading_deg: -42.1
  goal: [3.08, 2.83]
- id: deploy-021/005
  start: [9.62, 10.18]
  start_heading_deg: -128.1
  goal: [1.78, 10.12]
- id: deploy-021/006
  start: [4.23, 10.83]
  start_heading_deg: 68.5
  goal: [8.08, 7.18]
- id: deploy-021/007
  start: [3.18, 2.58]
  start_heading_deg: 98.9
  goal: [9.88, 6.68]
- id: deploy-021/008
  start: [14.03, 3.12]
  start_heading_deg: -52.5
  goal: [1.18, 2.48]
- id: deploy-021/009
  start: [9.93, 0.58]
  start_heading_deg: 43.7
  goal: [13.43, 5.08]
- id: deploy-021/010
  start: [12.38, 0.48]
  start_heading_deg: 85.9
  goal: [8.12, 5.08]
- id: deploy-021/011
  start: [6.48, 4.88]
  start_heading_deg: -16.0
  goal: [1.62, 10.33]
- id: deploy-021/012
  start: [6.43, 4.28]
  start_heading_deg: -160.2
  goal: [13.73, 3.18]
- id: deploy-021/013
  start: [2.83, 4.62]
  start_heading_deg: -7.7
  goal: [7.98, 10.73]
- id: deploy-021/014
  start: [13.33, 9.18]
  start_heading_deg: -53.1
  goal: [3.33, 10.38]
- id: deploy-021/015
  start: [12.33, 6.03]
  start_heading_deg: -172.5
  goal: [8.22, 10.62]
- id: deploy-021/016
  start: [14.08, 2.02]
  start_heading_deg: 116.8
  goal: [3.38, 4.48]
- id: deploy-021/017
  start: [11.93, 9.68]
  start_heading_deg: 91.7
  goal: [1.68, 1.07]
- id: deploy-021/018
  start: [12.23, 9.08]
  start_heading_deg: 27.3
  goal: [5.53, 5.68]
- id: deploy-021/019
  start: [8.58, 6.53]
  start_heading_deg: 87.4
  goal: [4.42, 1.93]
- id: deploy-021/020
  start: [4.28, 9.33]
  start_heading_deg: -143.0
  goal: [14.48, 8.18]
- id: deploy-021/021
  start: [13.68, 10.23]
  start_heading_deg: -46.2
  goal: [4.17, 10.98]
- id: deploy-021/022
  start: [12.78, 4.98]
  start_heading_deg: 173.5
  goal: [8.43, 2.33]
- id: deploy-021/023
  start: [14.93, 0.48]
  start_heading_deg: 41.9
  goal: [9.83, 5.83]
- id: deploy-021/024
  start: [13.73, 10.62]
  start_heading_deg: 110.7
  goal: [0.88, 4.53]
