# generated: askhelp scenarios generate --style train --seed 101 (scene 27)
format: askhelp-scenario/1
name: train-027
split: train
scene:
  size: [10.6, 7.9]
  wall_height: 2.5
  wall_thickness: 0.15
  floor_color: '#8a8a86'
  wall_color: '#b9c2c8'
  ceiling_color: '#ece6da'
  floor_texture: {kind: planks, color2: '#71716d', scale: 1.0}
  wall_texture: {kind: stripes, color2: '#979fa4', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [10.6, 0.0]
  - - [0.0, 2.61]
    - [0.37, 2.61]
  - - [1.6, 2.61]
    - [3.52, 2.61]
  - - [3.52, 3.13]
    - [4.22, 3.13]
  - - [5.38, 3.13]
    - [8.8, 3.13]
  - - [10.03, 3.13]
    - [10.6, 3.13]
  - - [0.0, 5.21]
    - [3.52, 5.21]
  - - [0.0, 7.9]
    - [10.6, 7.9]
  - - [0.0, 0.0]
    - [0.0, 7.9]
  - - [3.52, 0.0]
    - [3.52, 3.65]
  - - [3.52, 4.88]
    - [3.52, 5.97]
  - - [3.52, 7.18]
    - [3.52, 7.9]
  - - [6.15, 3.13]
    - [6.15, 3.51]
  - - [6.15, 4.79]
    - [6.15, 7.9]
  - - [6.5, 0.0]
    - [6.5, 0.5]
  - - [6.5, 1.79]
    - [6.5, 3.13]
  - - [7.76, 3.13]
    - [7.76, 6.29]
  - - [7.76, 7.58]
    - [7.76, 7.9]
  - - [10.6, 0.0]
    - [10.6, 7.9]
  obstacles:
  - shape: cylinder
    center: [9.65, 5.51]
    radius: 0.26
    height: 1.01
    color: '#8f3b2e'
  - shape: box
    center: [5.87, 5.96]
    size: [0.83, 0.35, 1.67]
    yaw_deg: 91.1
    color: '#7b4a2a'
  - shape: box
    center: [5.12, 7.64]
    size: [1.11, 0.31, 1.75]
    yaw_deg: 1.6
    color: '#5c3b24'
  - shape: box
    center: [2.07, 0.71]
    size: [0.48, 0.51, 0.92]
    yaw_deg: 75.5
    color: '#7b4a2a'
  - shape: box
    center: [3.01, 1.43]
    size: [0.48, 0.53, 0.97]
    yaw_deg: 14.6
    color: '#a67b5b'
episodes:
- id: train-027/000
  start: [8.18, 6.38]
  start_heading_deg: -0.3
  goal: [4.78, 3.98]
- id: train-027/001
  start: [9.22, 4.53]
  start_heading_deg: 58.0
  goal: [4.67, 4.83]
- id: train-027/002
  start: [7.28, 6.33]
  start_heading_deg: 19.3
  goal: [5.62, 0.58]
- id: train-027/003
  start: [8.22, 6.68]
  start_heading_deg: 98.9
  goal: [4.33, 4.58]
- id: train-027/004
  start: [0.83, 2.98]
  start_heading_deg: 42.4
  goal: [8.93, 4.12]
- id: train-027/005
  start: [7.78, 0.73]
  start_heading_deg: 114.4
  goal: [0.88, 2.48]
- id: train-027/006
  start: [1.38, 3.78]
  start_heading_deg: 59.2
  goal: [5.58, 2.08]
- id: train-027/007
  start: [4.23, 5.23]
  start_heading_deg: -16.8
  goal: [9.53, 4.38]
- id: train-027/008
  start: [1.18, 1.43]
  start_heading_deg: -49.4
  goal: [0.48, 6.28]
- id: train-027/009
  start: [2.12, 2.98]
  start_heading_deg: 0.7
  goal: [9.47, 1.78]
- id: train-027/010
  start: [2.53, 2.98]
  start_heading_deg: 60.7
  goal: [8.53, 2.73]
- id: train-027/011
  start: [3.93, 1.98]
  start_heading_deg: -100.7
  goal: [1.33, 2.88]
- id: train-027/012
  start: [2.43, 6.43]
  start_heading_deg: -139.4
  goal: [9.47, 1.07]
- id: train-027/013
  start: [5.33, 1.03]
  start_heading_deg: -170.2
  goal: [2.58, 0.62]
- id: train-027/014
  start: [10.23, 6.62]
  start_heading_deg: 91.1
  goal: [5.88, 1.73]
- id: train-027/015
  start: [2.02, 2.23]
  start_heading_deg: 155.0
  goal: [9.88, 6.03]
- id: train-027/016
  start: [1.58, 3.93]
  start_heading_deg: -70.9
  goal: [4.33, 1.83]
- id: train-027/017
  start: [9.38, 7.53]
  start_heading_deg: -127.6
  goal: [5.68, 6.88]
- id: train-027/018
  start: [7.58, 7.28]
  start_heading_deg: -111.6
  goal: [4.23, 4.33]
- id: train-027/019
  start: [1.12, 7.23]
  start_heading_deg: -150.1
  goal: [8.12, 7.12]
- id: train-027/020
  start: [5.93, 2.18]
  start_heading_deg: -54.3
  goal: [7.33, 5.43]
- id: train-027/021
  start: [9.93, 3.62]
  start_heading_deg: -0.8
  goal: [1.62, 7.28]
- id: train-027/022
  start: [9.18, 3.33]
  start_heading_deg: -30.8
  goal: [4.53, 6.33]
- id: train-027/023
  start: [1.33, 5.62]
  start_heading_deg: 11.8
  goal: [8.93, 2.12]
- id: train-027/024
  start: [8.08, 7.33]
  start_heading_deg: -84.1
  goal: [1.12, 6.88]
