# generated: askhelp scenarios generate --style val --seed 404 (scene 4)
format: askhelp-scenario/1
name: deploy-004
split: deploy
scene:
  size: [14.4, 10.6]
  wall_height: 2.6
  wall_thickness: 0.15
  floor_color: '#7f8c8d'
  wall_color: '#b7cbbf'
  ceiling_color: '#fafafa'
  floor_texture: {kind: tiles, color2: '#5f6969', scale: 1.0}
  walls:
  - - [0.0, 0.0]
    - [14.4, 0.0]
  - - [0.0, 2.73]
    - [4.19, 2.73]
  - - [5.45, 2.8]
    - [9.33, 2.8]
  - - [10.2, 2.8]
    - [11.56, 2.8]
  - - [11.56, 2.88]
    - [12.84, 2.88]
  - - [13.82, 2.88]
    - [14.4, 2.88]
  - - [11.56, 4.24]
    - [12.81, 4.24]
  - - [13.63, 4.24]
    - [14.4, 4.24]
  - - [0.0, 6.68]
    - [1.77, 6.68]
  - - [2.67, 6.68]
    - [4.19, 6.68]
  - - [5.45, 6.7]
    - [9.66, 6.7]
  - - [10.64, 6.7]
    - [14.4, 6.7]
  - - [0.0, 10.6]
    - [14.4, 10.6]
  - - [0.0, 0.0]
    - [0.0, 10.6]
  - - [4.19, 0.0]
    - [4.19, 1.22]
  - - [4.19, 2.12]
    - [4.19, 3.88]
  - - [4.19, 4.82]
    - [4.19, 7.32]
  - - [4.19, 8.28]
    - [4.19, 10.6]
  - - [5.45, 0.0]
    - [5.45, 1.01]
  - - [5.45, 1.87]
    - [5.45, 4.53]
  - - [5.45, 5.43]
    - [5.45, 8.26]
  - - [5.45, 9.14]
    - [5.45, 10.6]
  - - [8.25, 0.0]
    - [8.25, 2.8]
  - - [8.46, 2.8]
    - [8.46, 4.6]
  - - [8.46, 5.59]
    - [8.46, 6.7]
  - - [8.99, 6.7]
    - [8.99, 10.6]
  - - [11.56, 0.0]
    - [11.56, 4.87]
  - - [11.56, 5.75]
    - [11.56, 6.7]
  - - [11.78, 6.7]
    - [11.78, 9.34]
  - - [11.78, 10.25]
    - [11.78, 10.6]
  - - [14.4, 0.0]
    - [14.4, 10.6]
  obstacles:
  - shape: cylinder
    center: [4.9, 3.36]
    radius: 0.24
    height: 0.52
    color: '#16a085'
  - shape: box
    center: [12.49, 7.07]
    size: [1.12, 0.52, 0.99]
    yaw_deg: -1.6
    color: '#34495e'
  - shape: box
    center: [14.11, 9.34]
    size: [1.58, 0.38, 1.94]
    yaw_deg: 89.0
    color: '#34495e'
  - shape: box
    center: [12.88, 8.63]
    size: [0.49, 0.49, 0.9]
    yaw_deg: 59.2
    color: '#8e44ad'
  - shape: box
    center: [9.9, 8.61]
    size: [0.54, 0.5, 0.96]
    yaw_deg: 1.8
    color: '#2e4a62'
  - shape: cylinder
    center: [10.91, 9.07]
    radius: 0.26
    height: 1.1
    color: '#2e4a62'
  - shape: box
    center: [7.33, 10.07]
    size: [2.07, 0.84, 0.79]
    yaw_deg: 2.7
    color: '#27ae60'
  - shape: box
    center: [7.12, 8.42]
    size: [1.25, 0.66, 0.75]
    yaw_deg: 155.0
    color: '#c0392b'
  - shape: box
    center: [6.78, 7.08]
    size: [0.97, 0.55, 0.94]
    yaw_deg: 2.9
    color: '#f1c40f'
  - shape: box
    center: [12.9, 1.7]
    size: [1.18, 0.61, 0.78]
    yaw_deg: 143.6
    color: '#f1c40f'
  - shape: cylinder
    center: [10.46, 4.6]
    radius: 0.23
    height: 0.42
    color: '#34495e'
  - shape: box
    center: [11.23, 3.62]
    size: [0.64, 0.45, 1.29]
    yaw_deg: 92.3
    color: '#16a085'
  - shape: box
    center: [6.98, 5.52]
    size: [0.54, 0.48, 0.93]
    yaw_deg: 137.7
    color: '#8e44ad'
  - shape: cylinder
    center: [7.29, 3.47]
    radius: 0.23
    height: 1.2
    color: '#8e44ad'
  - shape: box
    center: [11.21, 0.75]
    size: [0.83, 0.48, 1.12]
    yaw_deg: 91.7
    color: '#8e44ad'
  - shape: cylinder
    center: [9.97, 0.56]
    radius: 0.22
    height: 0.45
    color: '#f1c40f'
  - shape: cylinder
    center: [5.95, 0.36]
    radius: 0.23
    height: 0.48
    color: '#8e44ad'
  - shape: box
    center: [7.73, 0.99]
    size: [1.77, 0.82, 0.82]
    yaw_deg: 91.7
    color: '#27ae60'
  - shape: box
    center: [2.85, 10.23]
    size: [0.64, 0.52, 1.02]
    yaw_deg: -0.9
    color: '#f1c40f'
  - shape: box
    center: [0.54, 7.87]
    size: [1.91, 0.86, 0.78]
    yaw_deg: 92.5
    color: '#2e4a62'
  - shape: box
    center: [1.04, 10.29]
    size: [0.83, 0.41, 1.27]
    yaw_deg: -2.2
    color: '#ecf0f1'
  - shape: cylinder
    center: [2.25, 4.3]
    radius: 0.26
    height: 0.62
    color: '#ecf0f1'
episodes:
- id: deploy-004/000
  start: [2.38, 8.08]
  start_heading_deg: 30.3
  goal: [12.38, 3.28]
- id: deploy-004/001
  start: [1.53, 9.43]
  start_heading_deg: 2.0
  goal: [3.68, 2.08]
- id: deploy-004/002
  start: [3.03, 2.18]
  start_heading_deg: -109.5
  goal: [3.53, 3.68]
- id: deploy-004/003
  start: [12.43, 9.28]
  start_heading_deg: 20.2
  goal: [3.68, 1.73]
- id: deploy-004/004
  start: [7.83, 9.33]
  start_heading_deg: -78.8
  goal: [9.33, 4.88]
- id: deploy-004/005
  start: [1.38, 1.07]
  start_heading_deg: -5.2
  goal: [6.93, 4.12]
- id: deploy-004/006
  start: [3.38, 7.43]
  start_heading_deg: -167.9
  goal: [5.03, 1.33]
- id: deploy-004/007
  start: [5.12, 6.08]
  start_heading_deg: -120.4
  goal: [6.93, 1.73]
- id: deploy-004/008
  start: [2.68, 1.93]
  start_heading_deg: -18.2
  goal: [6.73, 4.88]
- id: deploy-004/009
  start: [6.98, 2.12]
  start_heading_deg: -23.3
  goal: [9.68, 6.33]
- id: deploy-004/010
  start: [4.88, 5.38]
  start_heading_deg: 119.0
  goal: [8.83, 0.62]
- id: deploy-004/011
  start: [2.18, 1.62]
  start_heading_deg: -168.4
  goal: [9.18, 3.88]
- id: deploy-004/012
  start: [13.58, 9.62]
  start_heading_deg: -145.1
  goal: [6.93, 2.08]
- id: deploy-004/013
  start: [12.93, 8.03]
  start_heading_deg: -147.1
  goal: [9.58, 5.08]
- id: deploy-004/014
  start: [6.08, 5.53]
  start_heading_deg: 90.3
  goal: [10.53, 9.83]
- id: deploy-004/015
  start: [12.88, 3.33]
  start_heading_deg: 36.1
  goal: [2.08, 6.28]
- id: deploy-004/016
  start: [7.98, 4.53]
  start_heading_deg: -165.1
  goal: [9.28, 3.68]
- id: deploy-004/017
  start: [10.28, 1.78]
  start_heading_deg: 86.7
  goal: [1.12, 5.38]
- id: deploy-004/018
  start: [4.93, 8.88]
  start_heading_deg: -105.7
  goal: [9.88, 8.08]
- id: deploy-004/019
  start: [8.58, 2.48]
  start_heading_deg: 162.1
  goal: [12.23, 7.73]
- id: deploy-004/020
  start: [6.43, 2.18]
  start_heading_deg: 136.4
  goal: [2.78, 9.12]
- id: deploy-004/021
  start: [2.33, 9.12]
  start_heading_deg: 161.6
  goal: [9.03, 0.68]
- id: deploy-004/022
  start: [3.73, 3.43]
  start_heading_deg: -38.3
  goal: [10.48, 3.12]
- id: deploy-004/023
  start: [0.88, 4.53]
  start_heading_deg: 151.5
  goal: [8.22, 8.68]
- id: deploy-004/024
  start: [12.78, 9.58]
  start_heading_deg: -73.6
  goal: [11.23, 1.62]
