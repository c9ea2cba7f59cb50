# generated: askhelp scenarios generate --style train --seed 101 (scene 29)
format: askhelp-scenario/1
name: train-029
split: train
scene:
  size: [9.1, 7.7]
  wall_height: 2.5
  wall_thickness: 0.15
  floor_color: '#b5aa98'
  wall_color: '#b9c2c8'
  ceiling_color: '#f2efe8'
  floor_texture: {kind: planks, color2: '#948b7c', scale: 1.0}
  walls:
  - - [0.0, 0.0]
    - [9.1, 0.0]
  - - [4.78, 3.41]
    - [9.1, 3.41]
  - - [0.0, 5.03]
    - [3.2, 5.03]
  - - [0.0, 7.7]
    - [9.1, 7.7]
  - - [0.0, 0.0]
    - [0.0, 7.7]
  - - [3.2, 0.0]
    - [3.2, 3.21]
  - - [3.2, 4.27]
    - [3.2, 5.33]
  - - [3.2, 7.39]
    - [3.2, 7.7]
  - - [4.78, 0.0]
    - [4.78, 0.67]
  - - [4.78, 1.96]
    - [4.78, 3.83]
  - - [4.78, 7.18]
    - [4.78, 7.7]
  - - [9.1, 0.0]
    - [9.1, 7.7]
  obstacles:
  - shape: box
    center: [6.44, 6.8]
    size: [2.01, 1.58, 0.57]
    yaw_deg: 0.9
    color: '#4a3526'
  - shape: box
    center: [7.24, 0.97]
    size: [1.3, 0.71, 0.75]
    yaw_deg: 8.7
    color: '#7b4a2a'
  - shape: box
    center: [1.57, 0.55]
    size: [0.5, 0.51, 0.9]
    yaw_deg: 47.9
    color: '#a67b5b'
  - shape: cylinder
    center: [0.93, 1.74]
    radius: 0.21
    height: 0.62
    color: '#5c3b24'
episodes:
- id: train-029/000
  start: [4.08, 2.33]
  start_heading_deg: -165.4
  goal: [0.38, 2.78]
- id: train-029/001
  start: [6.78, 2.23]
  start_heading_deg: -132.7
  goal: [7.18, 5.68]
- id: train-029/002
  start: [1.78, 1.33]
  start_heading_deg: 86.9
  goal: [8.43, 4.03]
- id: train-029/003
  start: [4.53, 5.03]
  start_heading_deg: 155.1
  goal: [1.88, 4.38]
- id: train-029/004
  start: [4.08, 2.68]
  start_heading_deg: -137.2
  goal: [7.23, 4.12]
- id: train-029/005
  start: [5.68, 1.93]
  start_heading_deg: -32.5
  goal: [7.48, 4.73]
- id: train-029/006
  start: [1.88, 5.68]
  start_heading_deg: 105.9
  goal: [0.53, 2.88]
- id: train-029/007
  start: [6.68, 3.93]
  start_heading_deg: -38.9
  goal: [4.03, 0.73]
- id: train-029/008
  start: [6.62, 2.93]
  start_heading_deg: 82.8
  goal: [4.62, 5.18]
- id: train-029/009
  start: [8.47, 4.33]
  start_heading_deg: 5.0
  goal: [6.78, 3.03]
- id: train-029/010
  start: [3.93, 6.58]
  start_heading_deg: 147.9
  goal: [5.62, 1.48]
- id: train-029/011
  start: [0.48, 1.48]
  start_heading_deg: -35.4
  goal: [1.68, 6.23]
- id: train-029/012
  start: [3.78, 2.38]
  start_heading_deg: 147.5
  goal: [2.27, 3.23]
- id: train-029/013
  start: [7.78, 5.08]
  start_heading_deg: -16.5
  goal: [8.18, 2.98]
- id: train-029/014
  start: [7.62, 1.88]
  start_heading_deg: 143.0
  goal: [3.43, 6.48]
- id: train-029/015
  start: [2.12, 5.88]
  start_heading_deg: -86.9
  goal: [1.23, 2.73]
- id: train-029/016
  start: [4.53, 1.48]
  start_heading_deg: -149.8
  goal: [8.33, 5.93]
- id: train-029/017
  start: [6.43, 2.12]
  start_heading_deg: -83.2
  goal: [6.18, 4.98]
- id: train-029/018
  start: [6.98, 1.73]
  start_heading_deg: -136.9
  goal: [3.73, 6.48]
- id: train-029/019
  start: [0.33, 4.62]
  start_heading_deg: -150.6
  goal: [3.48, 6.12]
- id: train-029/020
  start: [4.38, 3.33]
  start_heading_deg: 40.3
  goal: [5.33, 4.12]
- id: train-029/021
  start: [1.68, 7.33]
  start_heading_deg: 1.6
  goal: [5.62, 2.98]
- id: train-029/022
  start: [4.73, 1.28]
  start_heading_deg: 152.6
  goal: [0.48, 0.48]
- id: train-029/023
  start: [0.38, 4.23]
  start_heading_deg: -171.3
  goal: [5.38, 5.33]
- id: train-029/024
  start: [7.33, 5.53]
  start_heading_deg: 160.3
  goal: [4.38, 0.83]
