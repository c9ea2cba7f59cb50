# generated: askhelp scenarios generate --style train --seed 101 (scene 7)
format: askhelp-scenario/1
name: train-007
split: train
scene:
  size: [13.3, 9.5]
  wall_height: 2.5
  wall_thickness: 0.15
  floor_color: '#8a8a86'
  wall_color: '#c9b79c'
  ceiling_color: '#f7f7f7'
  floor_texture: {kind: planks, color2: '#71716d', scale: 1.0}
  walls:
  - - [0.0, 0.0]
    - [13.3, 0.0]
  - - [0.0, 2.81]
    - [0.72, 2.81]
  - - [1.83, 2.81]
    - [6.47, 2.81]
  - - [7.71, 2.81]
    - [8.98, 2.81]
  - - [8.98, 3.16]
    - [10.11, 3.16]
  - - [11.34, 3.16]
    - [13.3, 3.16]
  - - [5.11, 5.49]
    - [8.98, 5.49]
  - - [8.98, 5.78]
    - [11.48, 5.78]
  - - [12.67, 5.78]
    - [13.3, 5.78]
  - - [0.0, 6.5]
    - [2.98, 6.5]
  - - [4.02, 6.5]
    - [5.11, 6.5]
  - - [0.0, 9.5]
    - [13.3, 9.5]
  - - [0.0, 0.0]
    - [0.0, 9.5]
  - - [3.36, 0.0]
    - [3.36, 2.81]
  - - [5.11, 2.81]
    - [5.11, 3.54]
  - - [5.11, 4.65]
    - [5.11, 7.52]
  - - [5.11, 8.6]
    - [5.11, 9.5]
  - - [8.98, 0.0]
    - [8.98, 3.58]
  - - [8.98, 4.69]
    - [8.98, 9.5]
  - - [13.3, 0.0]
    - [13.3, 9.5]
  obstacles:
  - shape: box
    center: [9.76, 8.84]
    size: [0.5, 0.51, 0.98]
    yaw_deg: 143.9
    color: '#8f3b2e'
  - shape: box
    center: [11.07, 7.16]
    size: [0.9, 0.64, 0.74]
    yaw_deg: 55.0
    color: '#5a6270'
  - shape: cylinder
    center: [9.37, 2.7]
    radius: 0.25
    height: 1.2
    color: '#3f2f25'
  - shape: box
    center: [6.51, 4.24]
    size: [1.22, 0.63, 0.74]
    yaw_deg: 88.0
    color: '#5c3b24'
  - shape: box
    center: [1.05, 6.79]
    size: [1.23, 0.37, 1.56]
    yaw_deg: 1.8
    color: '#5a6270'
  - shape: box
    center: [3.21, 3.33]
    size: [2.2, 0.82, 0.86]
    yaw_deg: 0.5
    color: '#4a3526'
  - shape: box
    center: [3.1, 5.06]
    size: [0.51, 0.5, 1.0]
    yaw_deg: 135.1
    color: '#8c6d4f'
  - shape: box
    center: [0.61, 4.87]
    size: [0.51, 0.47, 0.91]
    yaw_deg: 73.3
    color: '#8f3b2e'
episodes:
- id: train-007/000
  start: [7.83, 0.83]
  start_heading_deg: 85.5
  goal: [4.42, 8.33]
- id: train-007/001
  start: [7.18, 1.73]
  start_heading_deg: -74.8
  goal: [7.03, 6.62]
- id: train-007/002
  start: [8.43, 6.98]
  start_heading_deg: -61.1
  goal: [2.48, 5.58]
- id: train-007/003
  start: [6.83, 1.23]
  start_heading_deg: 68.6
  goal: [10.53, 8.62]
- id: train-007/004
  start: [6.08, 6.38]
  start_heading_deg: 134.2
  goal: [7.28, 0.73]
- id: train-007/005
  start: [9.68, 5.03]
  start_heading_deg: 42.2
  goal: [12.93, 7.23]
- id: train-007/006
  start: [10.58, 5.08]
  start_heading_deg: 113.1
  goal: [4.38, 7.33]
- id: train-007/007
  start: [7.62, 0.33]
  start_heading_deg: -78.7
  goal: [11.62, 8.28]
- id: train-007/008
  start: [9.78, 7.58]
  start_heading_deg: 127.2
  goal: [10.38, 2.23]
- id: train-007/009
  start: [2.08, 0.93]
  start_heading_deg: 161.3
  goal: [3.28, 5.58]
- id: train-007/010
  start: [11.12, 6.33]
  start_heading_deg: 108.2
  goal: [11.43, 8.93]
- id: train-007/011
  start: [7.83, 4.93]
  start_heading_deg: 46.3
  goal: [0.62, 8.78]
- id: train-007/012
  start: [12.58, 0.93]
  start_heading_deg: -158.9
  goal: [8.28, 1.07]
- id: train-007/013
  start: [2.43, 0.88]
  start_heading_deg: -127.4
  goal: [1.88, 8.88]
- id: train-007/014
  start: [10.43, 2.78]
  start_heading_deg: -116.8
  goal: [3.62, 7.18]
- id: train-007/015
  start: [3.53, 7.93]
  start_heading_deg: 54.0
  goal: [8.53, 3.68]
- id: train-007/016
  start: [1.48, 4.38]
  start_heading_deg: 49.2
  goal: [1.93, 7.73]
- id: train-007/017
  start: [5.78, 2.12]
  start_heading_deg: -58.6
  goal: [8.22, 6.28]
- id: train-007/018
  start: [4.67, 6.98]
  start_heading_deg: -171.4
  goal: [6.38, 0.88]
- id: train-007/019
  start: [6.43, 6.53]
  start_heading_deg: 53.4
  goal: [3.03, 0.83]
- id: train-007/020
  start: [6.58, 0.33]
  start_heading_deg: -53.0
  goal: [11.28, 0.88]
- id: train-007/021
  start: [5.08, 1.93]
  start_heading_deg: -76.6
  goal: [5.88, 6.98]
- id: train-007/022
  start: [7.93, 3.53]
  start_heading_deg: -50.8
  goal: [9.62, 6.58]
- id: train-007/023
  start: [11.83, 6.83]
  start_heading_deg: 69.9
  goal: [12.83, 1.48]
- id: train-007/024
  start: [6.53, 1.23]
  start_heading_deg: -35.7
  goal: [1.93, 2.12]
