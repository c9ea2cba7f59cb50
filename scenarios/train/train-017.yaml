# generated: askhelp scenarios generate --style train --seed 101 (scene 17)
format: askhelp-scenario/1
name: train-017
split: train
scene:
  size: [13.1, 7.0]
  wall_height: 2.5
  wall_thickness: 0.15
  floor_color: '#a0785a'
  wall_color: '#d8c0c0'
  ceiling_color: '#f2efe8'
  floor_texture: {kind: planks, color2: '#836249', scale: 1.0}
  walls:
  - - [0.0, 0.0]
    - [13.1, 0.0]
  - - [9.84, 2.77]
    - [10.34, 2.77]
  - - [11.62, 2.77]
    - [13.1, 2.77]
  - - [0.0, 3.48]
    - [1.42, 3.48]
  - - [2.59, 3.48]
    - [3.18, 3.48]
  - - [3.18, 3.84]
    - [3.53, 3.84]
  - - [6.11, 3.84]
    - [6.44, 3.84]
  - - [6.44, 4.23]
    - [8.34, 4.23]
  - - [9.48, 4.23]
    - [9.84, 4.23]
  - - [0.0, 7.0]
    - [13.1, 7.0]
  - - [0.0, 0.0]
    - [0.0, 7.0]
  - - [3.18, 0.0]
    - [3.18, 4.15]
  - - [3.18, 5.37]
    - [3.18, 7.0]
  - - [6.44, 0.0]
    - [6.44, 0.3]
  - - [6.44, 2.38]
    - [6.44, 5.21]
  - - [6.44, 6.38]
    - [6.44, 7.0]
  - - [9.84, 0.0]
    - [9.84, 0.38]
  - - [9.84, 2.45]
    - [9.84, 5.16]
  - - [9.84, 6.18]
    - [9.84, 7.0]
  - - [13.1, 0.0]
    - [13.1, 7.0]
  obstacles:
  - shape: box
    center: [12.84, 3.97]
    size: [1.18, 0.32, 1.26]
    yaw_deg: 88.4
    color: '#3f2f25'
  - shape: cylinder
    center: [10.88, 6.39]
    radius: 0.28
    height: 0.66
    color: '#6b4f3a'
  - shape: box
    center: [12.58, 1.7]
    size: [1.66, 0.84, 0.81]
    yaw_deg: 87.9
    color: '#5a6270'
  - shape: box
    center: [11.18, 1.32]
    size: [0.51, 0.48, 1.0]
    yaw_deg: 151.4
    color: '#3f2f25'
  - shape: cylinder
    center: [4.79, 2.08]
    radius: 0.15
    height: 0.91
    color: '#a67b5b'
  - shape: box
    center: [1.42, 6.46]
    size: [1.73, 0.87, 0.88]
    yaw_deg: 2.7
    color: '#4a3526'
  - shape: box
    center: [1.86, 0.68]
    size: [1.97, 1.15, 0.61]
    yaw_deg: -2.9
    color: '#4a3526'
episodes:
- id: train-017/000
  start: [7.38, 5.03]
  start_heading_deg: -101.3
  goal: [11.73, 3.08]
- id: train-017/001
  start: [1.23, 3.83]
  start_heading_deg: -89.9
  goal: [11.38, 3.43]
- id: train-017/002
  start: [7.62, 5.12]
  start_heading_deg: 37.7
  goal: [7.68, 2.02]
- id: train-017/003
  start: [4.93, 6.33]
  start_heading_deg: -118.4
  goal: [7.18, 2.27]
- id: train-017/004
  start: [1.73, 1.83]
  start_heading_deg: 88.7
  goal: [8.47, 1.73]
- id: train-017/005
  start: [1.93, 4.48]
  start_heading_deg: 120.0
  goal: [11.58, 0.98]
- id: train-017/006
  start: [11.03, 5.28]
  start_heading_deg: 150.7
  goal: [5.53, 3.88]
- id: train-017/007
  start: [0.98, 2.23]
  start_heading_deg: -47.8
  goal: [7.68, 2.93]
- id: train-017/008
  start: [1.93, 3.23]
  start_heading_deg: 69.8
  goal: [9.22, 0.48]
- id: train-017/009
  start: [10.38, 4.08]
  start_heading_deg: -27.1
  goal: [6.03, 4.93]
- id: train-017/010
  start: [8.47, 3.43]
  start_heading_deg: -22.8
  goal: [6.12, 2.27]
- id: train-017/011
  start: [9.03, 6.68]
  start_heading_deg: 69.2
  goal: [6.08, 4.23]
- id: train-017/012
  start: [0.53, 0.88]
  start_heading_deg: 135.4
  goal: [0.48, 5.08]
- id: train-017/013
  start: [9.43, 1.98]
  start_heading_deg: 106.0
  goal: [5.33, 4.93]
- id: train-017/014
  start: [1.83, 3.83]
  start_heading_deg: -132.4
  goal: [12.62, 5.62]
- id: train-017/015
  start: [4.58, 4.42]
  start_heading_deg: 160.9
  goal: [9.47, 2.53]
- id: train-017/016
  start: [4.33, 3.12]
  start_heading_deg: -178.7
  goal: [10.73, 5.08]
- id: train-017/017
  start: [4.08, 1.98]
  start_heading_deg: -94.9
  goal: [1.33, 4.78]
- id: train-017/018
  start: [4.08, 3.58]
  start_heading_deg: 16.3
  goal: [7.48, 4.83]
- id: train-017/019
  start: [1.12, 2.43]
  start_heading_deg: -144.3
  goal: [3.62, 1.78]
- id: train-017/020
  start: [11.93, 3.28]
  start_heading_deg: 65.7
  goal: [8.72, 4.23]
- id: train-017/021
  start: [9.22, 3.83]
  start_heading_deg: -26.3
  goal: [11.08, 3.18]
- id: train-017/022
  start: [0.88, 1.83]
  start_heading_deg: 153.7
  goal: [10.68, 2.33]
- id: train-017/023
  start: [8.58, 6.03]
  start_heading_deg: -71.2
  goal: [6.83, 3.33]
- id: train-017/024
  start: [10.33, 3.38]
  start_heading_deg: -159.0
  goal: [9.12, 2.33]
