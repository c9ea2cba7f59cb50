# generated: askhelp scenarios generate --style val --seed 404 (scene 9)
format: askhelp-scenario/1
name: deploy-009
split: deploy
scene:
  size: [12.7, 9.1]
  wall_height: 2.6
  wall_thickness: 0.15
  floor_color: '#b0b7a4'
  wall_color: '#9fb0bd'
  ceiling_color: '#fafafa'
  floor_texture: {kind: checker, color2: '#84897b', scale: 1.0}
  walls:
  - - [0.0, 0.0]
    - [12.7, 0.0]
  - - [0.0, 3.02]
    - [4.42, 3.02]
  - - [5.55, 3.96]
    - [6.83, 3.96]
  - - [7.76, 3.96]
    - [10.04, 3.96]
  - - [11.01, 3.96]
    - [12.7, 3.96]
  - - [5.55, 6.45]
    - [8.56, 6.45]
  - - [0.0, 6.57]
    - [4.42, 6.57]
  - - [8.56, 6.63]
    - [10.04, 6.63]
  - - [10.92, 6.63]
    - [12.7, 6.63]
  - - [0.0, 9.1]
    - [12.7, 9.1]
  - - [0.0, 0.0]
    - [0.0, 9.1]
  - - [4.42, 0.0]
    - [4.42, 0.98]
  - - [4.42, 1.97]
    - [4.42, 3.58]
  - - [4.42, 4.43]
    - [4.42, 7.73]
  - - [4.42, 8.57]
    - [4.42, 9.1]
  - - [5.55, 0.0]
    - [5.55, 1.21]
  - - [5.55, 2.18]
    - [5.55, 5.04]
  - - [5.55, 5.89]
    - [5.55, 7.49]
  - - [5.55, 8.34]
    - [5.55, 9.1]
  - - [8.56, 3.96]
    - [8.56, 7.07]
  - - [8.56, 7.91]
    - [8.56, 9.1]
  - - [9.3, 0.0]
    - [9.3, 3.96]
  - - [12.7, 0.0]
    - [12.7, 9.1]
  obstacles:
  - shape: cylinder
    center: [5.01, 2.92]
    radius: 0.17
    height: 0.67
    color: '#ecf0f1'
  - shape: box
    center: [11.17, 5.43]
    size: [0.53, 0.53, 0.95]
    yaw_deg: 76.0
    color: '#8e44ad'
  - shape: box
    center: [7.01, 8.2]
    size: [0.93, 0.72, 0.73]
    yaw_deg: 163.1
    color: '#34495e'
  - shape: box
    center: [7.78, 1.75]
    size: [0.92, 0.83, 0.77]
    yaw_deg: 149.5
    color: '#34495e'
  - shape: cylinder
    center: [2.97, 8.08]
    radius: 0.19
    height: 0.63
    color: '#34495e'
  - shape: box
    center: [0.4, 5.0]
    size: [0.7, 0.59, 1.03]
    yaw_deg: 90.1
    color: '#34495e'
  - shape: cylinder
    center: [1.28, 3.87]
    radius: 0.2
    height: 0.76
    color: '#34495e'
  - shape: box
    center: [2.72, 4.97]
    size: [0.5, 0.51, 0.87]
    yaw_deg: 16.3
    color: '#34495e'
  - shape: box
    center: [3.13, 6.26]
    size: [1.41, 0.4, 1.56]
    yaw_deg: 1.5
    color: '#27ae60'
  - shape: cylinder
    center: [1.08, 6.09]
    radius: 0.17
    height: 0.65
    color: '#2e4a62'
  - shape: box
    center: [2.04, 1.31]
    size: [1.35, 0.67, 0.73]
    yaw_deg: 51.0
    color: '#2e4a62'
  - shape: box
    center: [0.46, 0.68]
    size: [0.49, 0.48, 0.86]
    yaw_deg: 120.9
    color: '#8e44ad'
  - shape: cylinder
    center: [3.7, 0.4]
    radius: 0.23
    height: 0.75
    color: '#34495e'
episodes:
- id: deploy-009/000
  start: [0.73, 3.73]
  start_heading_deg: 26.4
  goal: [12.12, 6.98]
- id: deploy-009/001
  start: [8.43, 0.38]
  start_heading_deg: 91.7
  goal: [9.73, 4.83]
- id: deploy-009/002
  start: [11.98, 8.47]
  start_heading_deg: 114.8
  goal: [10.98, 4.62]
- id: deploy-009/003
  start: [10.62, 5.83]
  start_heading_deg: 79.4
  goal: [2.53, 4.08]
- id: deploy-009/004
  start: [4.03, 6.93]
  start_heading_deg: -96.2
  goal: [9.98, 2.98]
- id: deploy-009/005
  start: [5.73, 1.62]
  start_heading_deg: -137.6
  goal: [11.48, 2.48]
- id: deploy-009/006
  start: [3.73, 3.62]
  start_heading_deg: -24.8
  goal: [8.88, 2.98]
- id: deploy-009/007
  start: [4.88, 8.78]
  start_heading_deg: 81.1
  goal: [0.38, 2.62]
- id: deploy-009/008
  start: [4.93, 5.73]
  start_heading_deg: -109.9
  goal: [3.88, 1.43]
- id: deploy-009/009
  start: [7.88, 7.08]
  start_heading_deg: 65.4
  goal: [3.23, 2.33]
- id: deploy-009/010
  start: [8.12, 3.03]
  start_heading_deg: -49.4
  goal: [1.48, 2.38]
- id: deploy-009/011
  start: [4.78, 4.83]
  start_heading_deg: -138.8
  goal: [11.33, 5.98]
- id: deploy-009/012
  start: [4.78, 2.43]
  start_heading_deg: 8.0
  goal: [0.62, 4.12]
- id: deploy-009/013
  start: [9.73, 4.58]
  start_heading_deg: -89.8
  goal: [2.12, 3.53]
- id: deploy-009/014
  start: [11.58, 2.33]
  start_heading_deg: 61.1
  goal: [7.73, 4.48]
- id: deploy-009/015
  start: [11.08, 6.08]
  start_heading_deg: -111.3
  goal: [3.43, 0.93]
- id: deploy-009/016
  start: [8.83, 3.33]
  start_heading_deg: -92.6
  goal: [9.62, 5.83]
- id: deploy-009/017
  start: [3.38, 1.03]
  start_heading_deg: 149.9
  goal: [1.53, 7.68]
- id: deploy-009/018
  start: [6.33, 0.38]
  start_heading_deg: -90.6
  goal: [9.83, 7.78]
- id: deploy-009/019
  start: [11.73, 5.93]
  start_heading_deg: -24.0
  goal: [12.33, 7.53]
- id: deploy-009/020
  start: [5.93, 2.43]
  start_heading_deg: -19.3
  goal: [11.93, 3.03]
- id: deploy-009/021
  start: [12.18, 1.48]
  start_heading_deg: 145.0
  goal: [4.03, 8.18]
- id: deploy-009/022
  start: [11.68, 4.53]
  start_heading_deg: 63.8
  goal: [5.88, 4.67]
- id: deploy-009/023
  start: [2.18, 4.12]
  start_heading_deg: 16.9
  goal: [4.83, 7.18]
- id: deploy-009/024
  start: [2.18, 3.62]
  start_heading_deg: -91.7
  goal: [3.18, 1.62]
