# generated: askhelp scenarios generate --style train --seed 101 (scene 5)
format: askhelp-scenario/1
name: train-005
split: train
scene:
  size: [10.8, 10.7]
  wall_height: 2.5
  wall_thickness: 0.15
  floor_color: '#5d6166'
  wall_color: '#cdbb9e'
  ceiling_color: '#f2efe8'
  floor_texture: {kind: planks, color2: '#6d7278', scale: 1.0}
  walls:
  - - [0.0, 0.0]
    - [10.8, 0.0]
  - - [3.61, 4.31]
    - [5.0, 4.31]
  - - [6.13, 4.31]
    - [8.02, 4.31]
  - - [9.05, 4.31]
    - [10.8, 4.31]
  - - [0.0, 4.65]
    - [1.04, 4.65]
  - - [2.23, 4.65]
    - [3.61, 4.65]
  - - [0.0, 7.74]
    - [0.55, 7.74]
  - - [3.09, 7.74]
    - [4.04, 7.74]
  - - [5.2, 7.74]
    - [7.64, 7.74]
  - - [10.1, 7.74]
    - [10.8, 7.74]
  - - [0.0, 10.7]
    - [10.8, 10.7]
  - - [0.0, 0.0]
    - [0.0, 10.7]
  - - [3.61, 0.0]
    - [3.61, 2.1]
  - - [3.61, 3.27]
    - [3.61, 9.28]
  - - [3.61, 10.32]
    - [3.61, 10.7]
  - - [6.89, 0.0]
    - [6.89, 4.31]
  - - [7.11, 4.31]
    - [7.11, 5.14]
  - - [7.11, 7.34]
    - [7.11, 7.74]
  - - [7.29, 7.74]
    - [7.29, 8.32]
  - - [7.29, 9.44]
    - [7.29, 10.7]
  - - [10.8, 0.0]
    - [10.8, 10.7]
  obstacles:
  - shape: cylinder
    center: [5.81, 9.89]
    radius: 0.18
    height: 0.63
    color: '#5c3b24'
  - shape: box
    center: [6.01, 7.13]
    size: [0.5, 0.52, 0.98]
    yaw_deg: 124.4
    color: '#3d5a40'
  - shape: box
    center: [10.17, 2.38]
    size: [2.05, 1.05, 0.61]
    yaw_deg: 87.5
    color: '#6b4f3a'
  - shape: box
    center: [7.2, 1.01]
    size: [1.28, 0.41, 1.77]
    yaw_deg: 92.5
    color: '#5a6270'
  - shape: box
    center: [8.68, 2.06]
    size: [0.52, 0.51, 0.88]
    yaw_deg: 89.1
    color: '#a67b5b'
  - shape: box
    center: [4.17, 0.89]
    size: [0.52, 0.54, 0.92]
    yaw_deg: 91.2
    color: '#a67b5b'
  - shape: cylinder
    center: [2.55, 0.92]
    radius: 0.2
    height: 0.61
    color: '#6b4f3a'
  - shape: box
    center: [2.54, 4.06]
    size: [0.45, 0.54, 0.95]
    yaw_deg: 131.0
    color: '#4a3526'
  - shape: box
    center: [0.79, 2.61]
    size: [1.98, 1.36, 0.62]
    yaw_deg: 88.4
    color: '#3d5a40'
episodes:
- id: train-005/000
  start: [9.83, 5.43]
  start_heading_deg: 13.7
  goal: [1.53, 8.97]
- id: train-005/001
  start: [6.08, 8.78]
  start_heading_deg: -11.0
  goal: [8.38, 4.08]
- id: train-005/002
  start: [7.98, 0.78]
  start_heading_deg: -54.1
  goal: [4.67, 5.78]
- id: train-005/003
  start: [2.48, 5.62]
  start_heading_deg: 34.3
  goal: [4.42, 8.18]
- id: train-005/004
  start: [7.93, 3.33]
  start_heading_deg: -71.8
  goal: [1.88, 1.53]
- id: train-005/005
  start: [6.33, 2.88]
  start_heading_deg: 23.5
  goal: [9.33, 1.03]
- id: train-005/006
  start: [1.43, 5.68]
  start_heading_deg: 109.9
  goal: [9.98, 8.97]
- id: train-005/007
  start: [5.68, 6.23]
  start_heading_deg: -90.7
  goal: [1.93, 6.33]
- id: train-005/008
  start: [8.83, 1.12]
  start_heading_deg: 143.4
  goal: [3.03, 3.83]
- id: train-005/009
  start: [4.38, 2.62]
  start_heading_deg: 42.5
  goal: [1.83, 5.18]
- id: train-005/010
  start: [2.38, 9.58]
  start_heading_deg: -155.8
  goal: [6.58, 3.03]
- id: train-005/011
  start: [9.18, 3.38]
  start_heading_deg: 117.1
  goal: [0.98, 8.72]
- id: train-005/012
  start: [0.93, 7.08]
  start_heading_deg: 11.0
  goal: [5.18, 3.93]
- id: train-005/013
  start: [9.33, 3.62]
  start_heading_deg: 23.0
  goal: [1.98, 5.23]
- id: train-005/014
  start: [6.53, 9.93]
  start_heading_deg: -157.1
  goal: [2.38, 3.38]
- id: train-005/015
  start: [8.08, 5.88]
  start_heading_deg: -135.4
  goal: [2.73, 9.43]
- id: train-005/016
  start: [7.78, 1.43]
  start_heading_deg: -107.2
  goal: [2.48, 1.73]
- id: train-005/017
  start: [7.73, 9.53]
  start_heading_deg: 25.6
  goal: [4.28, 4.78]
- id: train-005/018
  start: [2.27, 8.93]
  start_heading_deg: 74.3
  goal: [8.58, 7.38]
- id: train-005/019
  start: [6.58, 5.03]
  start_heading_deg: -118.2
  goal: [10.33, 3.98]
- id: train-005/020
  start: [4.03, 4.98]
  start_heading_deg: 66.0
  goal: [1.78, 2.73]
- id: train-005/021
  start: [6.33, 8.22]
  start_heading_deg: -114.1
  goal: [8.93, 7.38]
- id: train-005/022
  start: [2.98, 5.68]
  start_heading_deg: -50.0
  goal: [5.83, 4.93]
- id: train-005/023
  start: [6.33, 3.68]
  start_heading_deg: -78.8
  goal: [0.83, 10.03]
- id: train-005/024
  start: [2.43, 8.38]
  start_heading_deg: -125.3
  goal: [10.03, 7.38]
