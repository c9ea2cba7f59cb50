# generated: askhelp scenarios generate --style val --seed 404 (scene 22)
format: askhelp-scenario/1
name: deploy-022
split: deploy
scene:
  size: [12.6, 11.5]
  wall_height: 2.6
  wall_thickness: 0.15
  floor_color: '#9aa5ad'
  wall_color: '#a7b9a5'
  ceiling_color: '#fafafa'
  floor_texture: {kind: tiles, color2: '#737b81', scale: 1.0}
  wall_texture: {kind: stripes, color2: '#7d8a7b', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [12.6, 0.0]
  - - [5.17, 3.74]
    - [11.13, 3.74]
  - - [12.12, 3.74]
    - [12.6, 3.74]
  - - [0.0, 4.7]
    - [3.93, 4.7]
  - - [5.17, 8.28]
    - [12.6, 8.28]
  - - [0.0, 8.3]
    - [3.93, 8.3]
  - - [0.0, 11.5]
    - [12.6, 11.5]
  - - [0.0, 0.0]
    - [0.0, 11.5]
  - - [3.93, 0.0]
    - [3.93, 1.29]
  - - [3.93, 2.15]
    - [3.93, 5.95]
  - - [3.93, 6.93]
    - [3.93, 9.38]
  - - [3.93, 10.25]
    - [3.93, 11.5]
  - - [5.17, 0.0]
    - [5.17, 0.5]
  - - [5.17, 3.36]
    - [5.17, 6.84]
  - - [5.17, 7.79]
    - [5.17, 9.91]
  - - [5.17, 10.81]
    - [5.17, 11.5]
  - - [7.69, 3.74]
    - [7.69, 4.04]
  - - [7.69, 4.96]
    - [7.69, 8.28]
  - - [7.77, 8.28]
    - [7.77, 10.09]
  - - [7.77, 10.94]
    - [7.77, 11.5]
  - - [8.18, 0.0]
    - [8.18, 1.16]
  - - [8.18, 1.96]
    - [8.18, 3.74]
  - - [9.33, 0.0]
    - [9.33, 0.71]
  - - [9.33, 1.65]
    - [9.33, 3.74]
  - - [10.15, 3.74]
    - [10.15, 4.72]
  - - [10.15, 5.68]
    - [10.15, 8.28]
  - - [10.18, 8.28]
    - [10.18, 9.43]
  - - [10.18, 10.27]
    - [10.18, 11.5]
  - - [12.6, 0.0]
    - [12.6, 11.5]
  obstacles:
  - shape: box
    center: [6.55, 8.9]
    size: [1.95, 1.03, 0.64]
    yaw_deg: 0.7
    color: '#27ae60'
  - shape: cylinder
    center: [6.41, 10.76]
    radius: 0.16
    height: 0.77
    color: '#ecf0f1'
  - shape: box
    center: [12.0, 7.19]
    size: [0.52, 0.52, 0.95]
    yaw_deg: 100.3
    color: '#34495e'
  - shape: cylinder
    center: [8.74, 6.04]
    radius: 0.2
    height: 0.6
    color: '#34495e'
  - shape: box
    center: [8.89, 7.6]
    size: [0.47, 0.53, 0.99]
    yaw_deg: 61.7
    color: '#c0392b'
  - shape: cylinder
    center: [5.66, 5.82]
    radius: 0.24
    height: 0.7
    color: '#ecf0f1'
  - shape: box
    center: [6.42, 3.41]
    size: [0.96, 0.46, 0.95]
    yaw_deg: 0.8
    color: '#8e44ad'
  - shape: cylinder
    center: [6.3, 1.17]
    radius: 0.19
    height: 0.76
    color: '#27ae60'
  - shape: cylinder
    center: [3.11, 10.9]
    radius: 0.29
    height: 1.05
    color: '#f1c40f'
  - shape: box
    center: [2.29, 9.98]
    size: [0.51, 0.45, 0.88]
    yaw_deg: 24.8
    color: '#16a085'
  - shape: box
    center: [2.42, 7.92]
    size: [0.8, 0.56, 1.31]
    yaw_deg: 1.6
    color: '#8e44ad'
  - shape: box
    center: [1.99, 6.03]
    size: [0.46, 0.55, 0.91]
    yaw_deg: 67.7
    color: '#16a085'
  - shape: cylinder
    center: [0.33, 2.36]
    radius: 0.17
    height: 0.91
    color: '#2e4a62'
  - shape: box
    center: [3.17, 4.35]
    size: [1.18, 0.48, 1.04]
    yaw_deg: 3.0
    color: '#c0392b'
episodes:
- id: deploy-022/000
  start: [2.27, 2.78]
  start_heading_deg: 61.5
  goal: [10.88, 10.48]
- id: deploy-022/001
  start: [1.62, 7.23]
  start_heading_deg: -164.4
  goal: [3.48, 2.38]
- id: deploy-022/002
  start: [11.33, 7.83]
  start_heading_deg: -155.0
  goal: [4.58, 0.93]
- id: deploy-022/003
  start: [0.58, 9.83]
  start_heading_deg: 104.1
  goal: [1.03, 1.93]
- id: deploy-022/004
  start: [1.23, 2.83]
  start_heading_deg: 83.7
  goal: [10.58, 7.62]
- id: deploy-022/005
  start: [11.62, 3.68]
  start_heading_deg: -90.1
  goal: [11.12, 10.23]
- id: deploy-022/006
  start: [5.28, 0.83]
  start_heading_deg: -100.6
  goal: [6.33, 5.08]
- id: deploy-022/007
  start: [9.28, 10.58]
  start_heading_deg: 0.2
  goal: [4.67, 2.58]
- id: deploy-022/008
  start: [10.73, 4.38]
  start_heading_deg: -85.2
  goal: [0.48, 3.98]
- id: deploy-022/009
  start: [11.28, 5.03]
  start_heading_deg: -12.3
  goal: [2.83, 3.62]
- id: deploy-022/010
  start: [8.28, 10.58]
  start_heading_deg: 63.1
  goal: [3.23, 0.53]
- id: deploy-022/011
  start: [4.23, 1.68]
  start_heading_deg: 118.1
  goal: [1.53, 5.18]
- id: deploy-022/012
  start: [10.68, 8.88]
  start_heading_deg: -16.9
  goal: [4.48, 8.58]
- id: deploy-022/013
  start: [3.33, 1.23]
  start_heading_deg: 116.7
  goal: [6.83, 4.93]
- id: deploy-022/014
  start: [8.88, 4.42]
  start_heading_deg: 167.6
  goal: [11.83, 3.33]
- id: deploy-022/015
  start: [4.38, 8.28]
  start_heading_deg: -179.7
  goal: [11.03, 9.33]
- id: deploy-022/016
  start: [0.62, 3.53]
  start_heading_deg: 98.6
  goal: [8.47, 5.28]
- id: deploy-022/017
  start: [10.93, 6.12]
  start_heading_deg: -132.5
  goal: [5.18, 1.33]
- id: deploy-022/018
  start: [1.78, 7.38]
  start_heading_deg: -73.5
  goal: [3.53, 10.23]
- id: deploy-022/019
  start: [6.38, 0.73]
  start_heading_deg: -108.8
  goal: [7.12, 10.93]
- id: deploy-022/020
  start: [7.38, 5.68]
  start_heading_deg: 8.9
  goal: [5.73, 0.73]
- id: deploy-022/021
  start: [6.33, 5.08]
  start_heading_deg: 116.9
  goal: [1.73, 2.58]
- id: deploy-022/022
  start: [2.38, 9.47]
  start_heading_deg: 97.6
  goal: [4.62, 2.98]
- id: deploy-022/023
  start: [10.03, 0.38]
  start_heading_deg: -164.6
  goal: [9.73, 5.08]
- id: deploy-022/024
  start: [8.08, 10.83]
  start_heading_deg: -114.3
  goal: [7.68, 3.38]
