# generated: askhelp scenarios generate --style val --seed 404 (scene 19)
format: askhelp-scenario/1
name: deploy-019
split: deploy
scene:
  size: [15.2, 9.5]
  wall_height: 2.6
  wall_thickness: 0.15
  floor_color: '#9aa5ad'
  wall_color: '#9fb0bd'
  ceiling_color: '#fafafa'
  floor_texture: {kind: tiles, color2: '#737b81', scale: 1.0}
  wall_texture: {kind: tiles, color2: '#77848d', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [15.2, 0.0]
  - - [4.1, 3.95]
    - [4.4, 3.95]
  - - [6.67, 3.95]
    - [11.1, 3.95]
  - - [12.33, 4.17]
    - [15.2, 4.17]
  - - [0.0, 4.74]
    - [0.65, 4.74]
  - - [3.7, 4.74]
    - [4.1, 4.74]
  - - [7.62, 6.78]
    - [11.1, 6.78]
  - - [4.1, 6.83]
    - [6.13, 6.83]
  - - [6.99, 6.83]
    - [7.62, 6.83]
  - - [12.33, 6.84]
    - [15.2, 6.84]
  - - [0.0, 9.5]
    - [15.2, 9.5]
  - - [0.0, 0.0]
    - [0.0, 9.5]
  - - [4.1, 0.0]
    - [4.1, 5.14]
  - - [4.1, 6.1]
    - [4.1, 9.5]
  - - [7.19, 0.0]
    - [7.19, 2.67]
  - - [7.19, 3.55]
    - [7.19, 3.95]
  - - [7.62, 3.95]
    - [7.62, 9.5]
  - - [8.4, 0.0]
    - [8.4, 2.47]
  - - [8.4, 3.3]
    - [8.4, 3.95]
  - - [11.1, 0.0]
    - [11.1, 2.37]
  - - [11.1, 3.28]
    - [11.1, 4.29]
  - - [11.1, 5.17]
    - [11.1, 7.26]
  - - [11.1, 9.03]
    - [11.1, 9.5]
  - - [12.33, 0.0]
    - [12.33, 1.08]
  - - [12.33, 2.07]
    - [12.33, 5.57]
  - - [12.33, 6.51]
    - [12.33, 7.66]
  - - [12.33, 8.55]
    - [12.33, 9.5]
  - - [15.2, 0.0]
    - [15.2, 9.5]
  obstacles:
  - shape: box
    center: [13.35, 5.1]
    size: [0.51, 0.47, 0.88]
    yaw_deg: 16.1
    color: '#16a085'
  - shape: cylinder
    center: [14.26, 6.49]
    radius: 0.2
    height: 0.57
    color: '#27ae60'
  - shape: cylinder
    center: [8.76, 7.23]
    radius: 0.22
    height: 0.63
    color: '#c0392b'
  - shape: cylinder
    center: [10.1, 8.64]
    radius: 0.21
    height: 0.63
    color: '#ecf0f1'
  - shape: box
    center: [9.16, 4.86]
    size: [0.46, 0.52, 0.88]
    yaw_deg: 125.7
    color: '#f1c40f'
  - shape: box
    center: [6.67, 8.44]
    size: [0.47, 0.49, 0.97]
    yaw_deg: 77.1
    color: '#34495e'
  - shape: box
    center: [7.24, 4.94]
    size: [0.67, 0.54, 1.39]
    yaw_deg: 92.8
    color: '#8e44ad'
  - shape: box
    center: [5.15, 6.53]
    size: [0.85, 0.39, 1.73]
    yaw_deg: -2.5
    color: '#c0392b'
  - shape: cylinder
    center: [5.58, 5.38]
    radius: 0.26
    height: 1.09
    color: '#16a085'
  - shape: box
    center: [9.25, 2.09]
    size: [0.55, 0.45, 0.91]
    yaw_deg: 37.8
    color: '#16a085'
  - shape: box
    center: [9.52, 0.54]
    size: [1.91, 0.86, 0.88]
    yaw_deg: -1.5
    color: '#16a085'
  - shape: box
    center: [4.66, 1.41]
    size: [1.88, 0.91, 0.86]
    yaw_deg: 92.2
    color: '#f1c40f'
  - shape: cylinder
    center: [6.62, 0.47]
    radius: 0.24
    height: 0.43
    color: '#8e44ad'
  - shape: cylinder
    center: [6.22, 1.43]
    radius: 0.2
    height: 0.57
    color: '#16a085'
  - shape: box
    center: [3.24, 8.57]
    size: [0.49, 0.49, 0.91]
    yaw_deg: 116.0
    color: '#f1c40f'
  - shape: box
    center: [0.57, 8.0]
    size: [1.98, 0.92, 0.76]
    yaw_deg: 87.3
    color: '#8e44ad'
  - shape: box
    center: [0.26, 5.68]
    size: [1.61, 0.31, 1.26]
    yaw_deg: 89.7
    color: '#f1c40f'
  - shape: cylinder
    center: [2.35, 6.65]
    radius: 0.16
    height: 1.24
    color: '#16a085'
  - shape: cylinder
    center: [1.87, 5.73]
    radius: 0.21
    height: 0.69
    color: '#8e44ad'
  - shape: box
    center: [2.33, 7.58]
    size: [0.53, 0.46, 0.91]
    yaw_deg: 92.0
    color: '#8e44ad'
  - shape: cylinder
    center: [1.94, 9.11]
    radius: 0.28
    height: 1.04
    color: '#34495e'
  - shape: box
    center: [0.75, 1.88]
    size: [1.95, 1.29, 0.59]
    yaw_deg: 91.4
    color: '#2e4a62'
  - shape: cylinder
    center: [2.13, 2.75]
    radius: 0.23
    height: 0.45
    color: '#c0392b'
  - shape: box
    center: [3.39, 2.2]
    size: [0.47, 0.5, 0.95]
    yaw_deg: 6.4
    color: '#34495e'
episodes:
- id: deploy-019/000
  start: [9.83, 5.28]
  start_heading_deg: -28.5
  goal: [14.33, 3.08]
- id: deploy-019/001
  start: [13.12, 7.83]
  start_heading_deg: -114.9
  goal: [6.33, 4.58]
- id: deploy-019/002
  start: [9.43, 7.38]
  start_heading_deg: 104.7
  goal: [0.33, 4.08]
- id: deploy-019/003
  start: [1.78, 5.12]
  start_heading_deg: 60.4
  goal: [5.08, 3.68]
- id: deploy-019/004
  start: [11.58, 3.88]
  start_heading_deg: -118.0
  goal: [2.18, 5.12]
- id: deploy-019/005
  start: [11.83, 1.28]
  start_heading_deg: -137.5
  goal: [1.93, 1.58]
- id: deploy-019/006
  start: [5.28, 9.18]
  start_heading_deg: -116.1
  goal: [2.53, 1.28]
- id: deploy-019/007
  start: [0.83, 6.28]
  start_heading_deg: 66.7
  goal: [10.28, 7.33]
- id: deploy-019/008
  start: [10.12, 3.23]
  start_heading_deg: 8.3
  goal: [2.12, 4.58]
- id: deploy-019/009
  start: [9.68, 6.28]
  start_heading_deg: 79.4
  goal: [9.43, 1.43]
- id: deploy-019/010
  start: [4.78, 8.68]
  start_heading_deg: 84.8
  goal: [5.03, 3.68]
- id: deploy-019/011
  start: [0.33, 3.88]
  start_heading_deg: -85.4
  goal: [12.73, 2.68]
- id: deploy-019/012
  start: [9.33, 8.62]
  start_heading_deg: 75.3
  goal: [10.28, 5.08]
- id: deploy-019/013
  start: [4.83, 2.62]
  start_heading_deg: 138.9
  goal: [12.48, 5.98]
- id: deploy-019/014
  start: [14.03, 8.38]
  start_heading_deg: -61.9
  goal: [4.73, 2.93]
- id: deploy-019/015
  start: [8.93, 6.38]
  start_heading_deg: 47.5
  goal: [10.83, 7.83]
- id: deploy-019/016
  start: [8.58, 5.43]
  start_heading_deg: 76.8
  goal: [2.38, 0.53]
- id: deploy-019/017
  start: [12.78, 3.68]
  start_heading_deg: 92.1
  goal: [11.83, 3.78]
- id: deploy-019/018
  start: [10.73, 5.48]
  start_heading_deg: 143.9
  goal: [14.83, 6.18]
- id: deploy-019/019
  start: [14.38, 4.98]
  start_heading_deg: 177.7
  goal: [2.58, 3.98]
- id: deploy-019/020
  start: [7.73, 0.73]
  start_heading_deg: -35.9
  goal: [13.33, 3.48]
- id: deploy-019/021
  start: [13.58, 8.12]
  start_heading_deg: 88.3
  goal: [6.88, 3.18]
- id: deploy-019/022
  start: [2.83, 1.23]
  start_heading_deg: 169.0
  goal: [14.33, 7.93]
- id: deploy-019/023
  start: [10.73, 9.08]
  start_heading_deg: -117.3
  goal: [5.98, 4.08]
- id: deploy-019/024
  start: [6.12, 8.53]
  start_heading_deg: 84.5
  goal: [13.03, 1.03]
