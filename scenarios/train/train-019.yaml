# generated: askhelp scenarios generate --style train --seed 101 (scene 19)
format: askhelp-scenario/1
name: train-019
split: train
scene:
  size: [10.2, 10.8]
  wall_height: 2.5
  wall_thickness: 0.15
  floor_color: '#8b5a2b'
  wall_color: '#d9cbb0'
  ceiling_color: '#f2efe8'
  floor_texture: {kind: planks, color2: '#a46a32', scale: 1.0}
  walls:
  - - [0.0, 0.0]
    - [10.2, 0.0]
  - - [2.66, 3.04]
    - [3.44, 3.04]
  - - [5.29, 3.04]
    - [7.85, 3.04]
  - - [9.89, 3.04]
    - [10.2, 3.04]
  - - [2.66, 4.47]
    - [4.25, 4.47]
  - - [5.43, 4.47]
    - [8.28, 4.47]
  - - [9.43, 4.47]
    - [10.2, 4.47]
  - - [0.0, 5.17]
    - [1.16, 5.17]
  - - [2.23, 5.17]
    - [2.66, 5.17]
  - - [0.0, 6.86]
    - [0.45, 6.86]
  - - [1.74, 6.86]
    - [2.66, 6.86]
  - - [2.66, 7.1]
    - [5.88, 7.1]
  - - [6.97, 7.1]
    - [7.57, 7.1]
  - - [7.57, 8.07]
    - [8.43, 8.07]
  - - [9.62, 8.07]
    - [10.2, 8.07]
  - - [0.0, 10.8]
    - [10.2, 10.8]
  - - [0.0, 0.0]
    - [0.0, 10.8]
  - - [2.66, 0.0]
    - [2.66, 1.41]
  - - [2.66, 2.51]
    - [2.66, 5.47]
  - - [2.66, 6.56]
    - [2.66, 10.8]
  - - [6.15, 0.0]
    - [6.15, 0.48]
  - - [6.15, 1.54]
    - [6.15, 3.04]
  - - [7.48, 0.0]
    - [7.48, 0.65]
  - - [7.48, 1.86]
    - [7.48, 3.04]
  - - [7.57, 4.47]
    - [7.57, 4.88]
  - - [7.57, 6.15]
    - [7.57, 8.92]
  - - [7.57, 10.44]
    - [7.57, 10.8]
  - - [10.2, 0.0]
    - [10.2, 10.8]
  obstacles:
  - shape: cylinder
    center: [7.13, 3.75]
    radius: 0.28
    height: 0.8
    color: '#3f2f25'
  - shape: box
    center: [5.43, 10.54]
    size: [1.3, 0.31, 1.78]
    yaw_deg: 0.3
    color: '#4a3526'
  - shape: box
    center: [3.83, 9.86]
    size: [1.05, 0.96, 0.74]
    yaw_deg: 100.6
    color: '#3d5a40'
  - shape: box
    center: [3.77, 7.64]
    size: [1.6, 0.87, 0.82]
    yaw_deg: 2.3
    color: '#3f2f25'
  - shape: box
    center: [3.76, 1.36]
    size: [0.51, 0.51, 0.98]
    yaw_deg: 42.0
    color: '#6b4f3a'
  - shape: box
    center: [0.62, 8.99]
    size: [1.99, 1.03, 0.53]
    yaw_deg: 87.7
    color: '#5a6270'
  - shape: box
    center: [2.13, 9.67]
    size: [2.0, 0.85, 0.82]
    yaw_deg: 92.8
    color: '#5c3b24'
episodes:
- id: train-019/000
  start: [6.62, 5.03]
  start_heading_deg: -125.4
  goal: [4.12, 0.93]
- id: train-019/001
  start: [9.83, 2.58]
  start_heading_deg: -134.3
  goal: [4.08, 5.08]
- id: train-019/002
  start: [3.68, 6.43]
  start_heading_deg: -2.7
  goal: [1.88, 2.12]
- id: train-019/003
  start: [8.62, 6.23]
  start_heading_deg: 72.4
  goal: [6.23, 8.62]
- id: train-019/004
  start: [6.68, 7.48]
  start_heading_deg: 139.1
  goal: [2.27, 7.33]
- id: train-019/005
  start: [8.18, 5.98]
  start_heading_deg: 169.7
  goal: [6.33, 9.93]
- id: train-019/006
  start: [9.18, 7.08]
  start_heading_deg: 96.6
  goal: [6.53, 2.73]
- id: train-019/007
  start: [3.23, 3.68]
  start_heading_deg: 36.6
  goal: [1.38, 2.18]
- id: train-019/008
  start: [3.28, 5.53]
  start_heading_deg: 33.3
  goal: [3.28, 1.93]
- id: train-019/009
  start: [1.12, 4.62]
  start_heading_deg: 88.0
  goal: [5.62, 8.18]
- id: train-019/010
  start: [3.93, 3.43]
  start_heading_deg: 175.3
  goal: [8.47, 3.83]
- id: train-019/011
  start: [0.73, 5.48]
  start_heading_deg: 128.8
  goal: [8.28, 3.68]
- id: train-019/012
  start: [7.78, 3.98]
  start_heading_deg: -46.2
  goal: [6.28, 5.43]
- id: train-019/013
  start: [9.68, 4.08]
  start_heading_deg: -121.5
  goal: [6.62, 2.33]
- id: train-019/014
  start: [0.33, 5.93]
  start_heading_deg: 159.8
  goal: [9.47, 0.78]
- id: train-019/015
  start: [1.98, 0.43]
  start_heading_deg: 72.2
  goal: [9.62, 0.78]
- id: train-019/016
  start: [4.42, 6.73]
  start_heading_deg: 118.6
  goal: [3.03, 3.88]
- id: train-019/017
  start: [6.53, 3.78]
  start_heading_deg: -81.9
  goal: [7.23, 10.12]
- id: train-019/018
  start: [1.62, 4.88]
  start_heading_deg: -96.8
  goal: [5.62, 0.62]
- id: train-019/019
  start: [6.18, 10.08]
  start_heading_deg: 174.8
  goal: [8.83, 6.58]
- id: train-019/020
  start: [6.73, 8.33]
  start_heading_deg: 71.9
  goal: [9.68, 7.73]
- id: train-019/021
  start: [4.17, 3.98]
  start_heading_deg: 87.9
  goal: [0.33, 7.78]
- id: train-019/022
  start: [9.62, 8.62]
  start_heading_deg: 159.4
  goal: [7.18, 8.43]
- id: train-019/023
  start: [5.43, 2.18]
  start_heading_deg: 81.1
  goal: [6.43, 6.23]
- id: train-019/024
  start: [9.53, 8.88]
  start_heading_deg: 23.1
  goal: [1.23, 6.98]
