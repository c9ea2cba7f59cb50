# generated: askhelp scenarios generate --style val --seed 404 (scene 13)
format: askhelp-scenario/1
name: deploy-013
split: deploy
scene:
  size: [12.5, 9.3]
  wall_height: 2.6
  wall_thickness: 0.15
  floor_color: '#7f8c8d'
  wall_color: '#9fb0bd'
  ceiling_color: '#fafafa'
  floor_texture: {kind: tiles, color2: '#5f6969', scale: 1.0}
  wall_texture: {kind: tiles, color2: '#77848d', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [12.5, 0.0]
  - - [6.56, 3.27]
    - [6.96, 3.27]
  - - [7.83, 3.27]
    - [10.61, 3.27]
  - - [11.49, 3.27]
    - [12.5, 3.27]
  - - [0.0, 3.37]
    - [0.85, 3.37]
  - - [1.72, 3.37]
    - [2.53, 3.37]
  - - [2.53, 3.54]
    - [3.46, 3.54]
  - - [4.39, 3.54]
    - [6.56, 3.54]
  - - [0.0, 4.75]
    - [0.32, 4.75]
  - - [1.29, 4.75]
    - [2.53, 4.75]
  - - [2.53, 6.28]
    - [10.47, 6.28]
  - - [11.35, 6.28]
    - [12.5, 6.28]
  - - [0.0, 9.3]
    - [12.5, 9.3]
  - - [0.0, 0.0]
    - [0.0, 9.3]
  - - [2.53, 0.0]
    - [2.53, 5.09]
  - - [2.53, 5.92]
    - [2.53, 9.3]
  - - [4.95, 6.28]
    - [4.95, 6.82]
  - - [4.95, 7.63]
    - [4.95, 9.3]
  - - [6.56, 0.0]
    - [6.56, 1.38]
  - - [6.56, 2.38]
    - [6.56, 6.28]
  - - [8.97, 3.27]
    - [8.97, 4.37]
  - - [8.97, 5.29]
    - [8.97, 6.28]
  - - [9.37, 0.0]
    - [9.37, 3.27]
  - - [9.68, 6.28]
    - [9.68, 7.52]
  - - [9.68, 8.45]
    - [9.68, 9.3]
  - - [10.09, 3.27]
    - [10.09, 5.04]
  - - [10.09, 5.94]
    - [10.09, 6.28]
  - - [12.5, 0.0]
    - [12.5, 9.3]
  obstacles:
  - shape: box
    center: [8.27, 6.6]
    size: [1.31, 0.42, 1.47]
    yaw_deg: 1.5
    color: '#2e4a62'
  - shape: box
    center: [7.85, 7.75]
    size: [0.53, 0.51, 0.86]
    yaw_deg: 90.8
    color: '#c0392b'
  - shape: box
    center: [7.35, 4.46]
    size: [0.52, 0.5, 0.98]
    yaw_deg: 148.5
    color: '#2e4a62'
  - shape: cylinder
    center: [10.3, 1.7]
    radius: 0.19
    height: 1.02
    color: '#f1c40f'
  - shape: cylinder
    center: [9.79, 1.0]
    radius: 0.17
    height: 0.57
    color: '#ecf0f1'
  - shape: cylinder
    center: [8.63, 1.14]
    radius: 0.21
    height: 0.59
    color: '#ecf0f1'
  - shape: box
    center: [7.24, 0.39]
    size: [1.02, 0.58, 1.13]
    yaw_deg: 2.1
    color: '#c0392b'
  - shape: box
    center: [8.81, 2.2]
    size: [0.51, 0.53, 0.91]
    yaw_deg: 24.6
    color: '#8e44ad'
  - shape: box
    center: [6.07, 5.24]
    size: [0.47, 0.5, 0.89]
    yaw_deg: 99.4
    color: '#8e44ad'
  - shape: box
    center: [4.51, 5.26]
    size: [1.48, 0.62, 0.73]
    yaw_deg: 58.5
    color: '#16a085'
  - shape: box
    center: [5.46, 3.83]
    size: [1.05, 0.36, 1.73]
    yaw_deg: -3.0
    color: '#2e4a62'
  - shape: cylinder
    center: [6.1, 0.9]
    radius: 0.16
    height: 0.58
    color: '#8e44ad'
  - shape: box
    center: [3.62, 1.76]
    size: [1.01, 0.68, 0.73]
    yaw_deg: 2.3
    color: '#f1c40f'
  - shape: cylinder
    center: [5.04, 2.98]
    radius: 0.19
    height: 0.63
    color: '#ecf0f1'
  - shape: cylinder
    center: [5.01, 1.86]
    radius: 0.21
    height: 0.64
    color: '#34495e'
  - shape: box
    center: [1.44, 7.13]
    size: [1.31, 0.66, 0.72]
    yaw_deg: 72.7
    color: '#34495e'
  - shape: cylinder
    center: [0.44, 6.02]
    radius: 0.15
    height: 0.97
    color: '#c0392b'
episodes:
- id: deploy-013/000
  start: [8.97, 0.68]
  start_heading_deg: -140.0
  goal: [8.18, 8.88]
- id: deploy-013/001
  start: [7.18, 8.33]
  start_heading_deg: -72.6
  goal: [1.03, 5.33]
- id: deploy-013/002
  start: [11.18, 4.38]
  start_heading_deg: -52.9
  goal: [2.48, 5.53]
- id: deploy-013/003
  start: [11.53, 2.08]
  start_heading_deg: -78.5
  goal: [5.38, 8.68]
- id: deploy-013/004
  start: [10.43, 2.27]
  start_heading_deg: 72.8
  goal: [6.62, 7.93]
- id: deploy-013/005
  start: [1.03, 1.58]
  start_heading_deg: -143.1
  goal: [12.18, 8.43]
- id: deploy-013/006
  start: [6.03, 6.78]
  start_heading_deg: -81.1
  goal: [5.78, 2.08]
- id: deploy-013/007
  start: [8.93, 2.83]
  start_heading_deg: -21.0
  goal: [9.58, 3.93]
- id: deploy-013/008
  start: [9.53, 7.88]
  start_heading_deg: 116.6
  goal: [5.88, 2.48]
- id: deploy-013/009
  start: [7.88, 4.23]
  start_heading_deg: -14.5
  goal: [4.28, 7.68]
- id: deploy-013/010
  start: [5.43, 2.02]
  start_heading_deg: 79.0
  goal: [3.78, 1.07]
- id: deploy-013/011
  start: [0.98, 1.33]
  start_heading_deg: -36.4
  goal: [11.28, 7.38]
- id: deploy-013/012
  start: [11.08, 5.88]
  start_heading_deg: 30.7
  goal: [1.28, 5.38]
- id: deploy-013/013
  start: [3.98, 4.08]
  start_heading_deg: -146.9
  goal: [10.93, 8.22]
- id: deploy-013/014
  start: [6.83, 7.78]
  start_heading_deg: -51.6
  goal: [9.38, 5.28]
- id: deploy-013/015
  start: [11.62, 4.23]
  start_heading_deg: -154.8
  goal: [6.03, 2.78]
- id: deploy-013/016
  start: [11.03, 6.28]
  start_heading_deg: 32.4
  goal: [1.12, 8.03]
- id: deploy-013/017
  start: [4.23, 0.62]
  start_heading_deg: 68.5
  goal: [11.03, 3.62]
- id: deploy-013/018
  start: [10.58, 4.62]
  start_heading_deg: -91.6
  goal: [1.23, 0.78]
- id: deploy-013/019
  start: [4.58, 8.68]
  start_heading_deg: 119.5
  goal: [11.98, 8.12]
- id: deploy-013/020
  start: [2.12, 0.68]
  start_heading_deg: 178.9
  goal: [11.48, 8.08]
- id: deploy-013/021
  start: [4.33, 2.43]
  start_heading_deg: -35.9
  goal: [10.23, 0.62]
- id: deploy-013/022
  start: [11.48, 5.73]
  start_heading_deg: 67.4
  goal: [4.12, 8.12]
- id: deploy-013/023
  start: [7.38, 3.03]
  start_heading_deg: -30.6
  goal: [7.28, 8.22]
- id: deploy-013/024
  start: [1.03, 1.73]
  start_heading_deg: -1.3
  goal: [12.18, 5.83]
