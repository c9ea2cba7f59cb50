# generated: askhelp scenarios generate --style train --seed 101 (scene 30)
format: askhelp-scenario/1
name: train-030
split: train
scene:
  size: [13.6, 9.0]
  wall_height: 2.5
  wall_thickness: 0.15
  floor_color: '#5d6166'
  wall_color: '#d9cbb0'
  ceiling_color: '#f2efe8'
  floor_texture: {kind: planks, color2: '#6d7278', scale: 1.0}
  walls:
  - - [0.0, 0.0]
    - [13.6, 0.0]
  - - [0.0, 2.98]
    - [0.93, 2.98]
  - - [2.23, 2.98]
    - [3.6, 2.98]
  - - [4.8, 2.98]
    - [5.54, 2.98]
  - - [5.54, 3.27]
    - [6.66, 3.27]
  - - [7.8, 3.27]
    - [10.25, 3.27]
  - - [10.25, 3.72]
    - [11.8, 3.72]
  - - [12.93, 3.72]
    - [13.6, 3.72]
  - - [10.25, 5.29]
    - [11.64, 5.29]
  - - [12.92, 5.29]
    - [13.6, 5.29]
  - - [0.0, 5.89]
    - [3.38, 5.89]
  - - [4.4, 5.89]
    - [7.33, 5.89]
  - - [8.49, 5.89]
    - [10.25, 5.89]
  - - [0.0, 9.0]
    - [13.6, 9.0]
  - - [0.0, 0.0]
    - [0.0, 9.0]
  - - [2.65, 0.0]
    - [2.65, 2.98]
  - - [2.88, 2.98]
    - [2.88, 3.33]
  - - [2.88, 5.34]
    - [2.88, 5.89]
  - - [5.11, 5.89]
    - [5.11, 6.26]
  - - [5.11, 8.34]
    - [5.11, 9.0]
  - - [5.54, 0.0]
    - [5.54, 5.89]
  - - [10.25, 0.0]
    - [10.25, 1.73]
  - - [10.25, 2.87]
    - [10.25, 6.3]
  - - [10.25, 8.6]
    - [10.25, 9.0]
  - - [13.6, 0.0]
    - [13.6, 9.0]
  obstacles:
  - shape: cylinder
    center: [10.71, 4.14]
    radius: 0.26
    height: 0.87
    color: '#6b4f3a'
  - shape: box
    center: [12.57, 1.5]
    size: [1.58, 0.61, 0.78]
    yaw_deg: 24.4
    color: '#5c3b24'
  - shape: box
    center: [7.5, 8.71]
    size: [1.2, 0.36, 1.73]
    yaw_deg: -0.3
    color: '#5a6270'
  - shape: box
    center: [6.62, 7.04]
    size: [0.45, 0.54, 0.87]
    yaw_deg: 28.2
    color: '#5a6270'
  - shape: box
    center: [8.69, 7.28]
    size: [1.21, 0.74, 0.78]
    yaw_deg: 92.8
    color: '#8c6d4f'
  - shape: box
    center: [1.27, 7.38]
    size: [0.98, 0.83, 0.76]
    yaw_deg: 170.2
    color: '#3d5a40'
  - shape: cylinder
    center: [6.15, 4.32]
    radius: 0.25
    height: 0.98
    color: '#5c3b24'
  - shape: box
    center: [8.8, 3.58]
    size: [1.52, 0.42, 1.81]
    yaw_deg: 0.3
    color: '#8f3b2e'
  - shape: box
    center: [6.73, 0.61]
    size: [1.97, 1.01, 0.56]
    yaw_deg: 3.0
    color: '#8f3b2e'
episodes:
- id: train-030/000
  start: [4.48, 3.12]
  start_heading_deg: -62.3
  goal: [6.18, 7.73]
- id: train-030/001
  start: [11.73, 2.78]
  start_heading_deg: 4.3
  goal: [6.62, 8.68]
- id: train-030/002
  start: [5.03, 1.48]
  start_heading_deg: 110.7
  goal: [9.83, 8.47]
- id: train-030/003
  start: [6.62, 8.18]
  start_heading_deg: 154.4
  goal: [12.28, 5.83]
- id: train-030/004
  start: [9.18, 4.48]
  start_heading_deg: -147.5
  goal: [0.58, 3.33]
- id: train-030/005
  start: [4.38, 3.73]
  start_heading_deg: 49.1
  goal: [7.48, 2.83]
- id: train-030/006
  start: [1.62, 4.88]
  start_heading_deg: -153.6
  goal: [9.38, 4.78]
- id: train-030/007
  start: [7.08, 6.58]
  start_heading_deg: 6.8
  goal: [13.03, 0.73]
- id: train-030/008
  start: [8.53, 4.78]
  start_heading_deg: -142.8
  goal: [1.78, 2.23]
- id: train-030/009
  start: [2.78, 8.03]
  start_heading_deg: -71.7
  goal: [1.53, 2.88]
- id: train-030/010
  start: [8.08, 0.62]
  start_heading_deg: 65.8
  goal: [5.88, 7.23]
- id: train-030/011
  start: [3.12, 0.78]
  start_heading_deg: -153.0
  goal: [5.88, 5.33]
- id: train-030/012
  start: [2.27, 8.62]
  start_heading_deg: 145.6
  goal: [5.93, 2.48]
- id: train-030/013
  start: [1.23, 2.02]
  start_heading_deg: 111.8
  goal: [3.08, 2.23]
- id: train-030/014
  start: [12.88, 0.68]
  start_heading_deg: 83.6
  goal: [8.38, 0.43]
- id: train-030/015
  start: [4.28, 2.33]
  start_heading_deg: 3.3
  goal: [2.33, 3.48]
- id: train-030/016
  start: [4.03, 2.33]
  start_heading_deg: 110.6
  goal: [1.88, 3.93]
- id: train-030/017
  start: [2.33, 0.38]
  start_heading_deg: -48.4
  goal: [7.73, 6.12]
- id: train-030/018
  start: [11.23, 7.03]
  start_heading_deg: 72.8
  goal: [1.78, 2.53]
- id: train-030/019
  start: [12.12, 7.18]
  start_heading_deg: 28.3
  goal: [8.38, 4.08]
- id: train-030/020
  start: [7.58, 4.08]
  start_heading_deg: -171.5
  goal: [2.98, 8.53]
- id: train-030/021
  start: [7.78, 6.53]
  start_heading_deg: -86.1
  goal: [13.23, 2.62]
- id: train-030/022
  start: [3.83, 1.48]
  start_heading_deg: -165.4
  goal: [7.43, 6.88]
- id: train-030/023
  start: [12.43, 6.83]
  start_heading_deg: 78.3
  goal: [13.18, 4.88]
- id: train-030/024
  start: [2.12, 0.38]
  start_heading_deg: -2.0
  goal: [0.43, 8.43]
