# generated: askhelp scenarios generate --style train --seed 101 (scene 22)
format: askhelp-scenario/1
name: train-022
split: train
scene:
  size: [10.3, 9.6]
  wall_height: 2.5
  wall_thickness: 0.15
  floor_color: '#7a4e2d'
  wall_color: '#c9b79c'
  ceiling_color: '#f7f7f7'
  floor_texture: {kind: planks, color2: '#8f5c35', scale: 1.0}
  wall_texture: {kind: noise, color2: '#a4967f', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [10.3, 0.0]
  - - [6.27, 3.37]
    - [8.8, 3.37]
  - - [9.86, 3.37]
    - [10.3, 3.37]
  - - [0.0, 3.48]
    - [3.11, 3.48]
  - - [3.11, 3.68]
    - [4.09, 3.68]
  - - [5.19, 3.68]
    - [6.27, 3.68]
  - - [0.0, 6.45]
    - [0.85, 6.45]
  - - [2.14, 6.45]
    - [3.71, 6.45]
  - - [5.0, 6.45]
    - [8.36, 6.45]
  - - [9.66, 6.45]
    - [10.3, 6.45]
  - - [0.0, 9.6]
    - [10.3, 9.6]
  - - [0.0, 0.0]
    - [0.0, 9.6]
  - - [2.62, 6.45]
    - [2.62, 9.6]
  - - [3.11, 0.0]
    - [3.11, 0.68]
  - - [3.11, 2.66]
    - [3.11, 4.86]
  - - [3.11, 5.92]
    - [3.11, 6.45]
  - - [5.34, 6.45]
    - [5.34, 7.77]
  - - [5.34, 8.93]
    - [5.34, 9.6]
  - - [6.27, 0.0]
    - [6.27, 0.38]
  - - [6.27, 1.42]
    - [6.27, 6.45]
  - - [10.3, 0.0]
    - [10.3, 9.6]
  obstacles:
  - shape: box
    center: [3.17, 7.71]
    size: [1.85, 0.88, 0.88]
    yaw_deg: 89.9
    color: '#4a3526'
  - shape: cylinder
    center: [8.26, 2.97]
    radius: 0.16
    height: 0.54
    color: '#5a6270'
episodes:
- id: train-022/000
  start: [9.43, 5.23]
  start_heading_deg: 119.8
  goal: [1.48, 4.23]
- id: train-022/001
  start: [0.53, 3.93]
  start_heading_deg: 78.2
  goal: [8.53, 1.78]
- id: train-022/002
  start: [3.88, 4.28]
  start_heading_deg: -90.6
  goal: [1.48, 2.78]
- id: train-022/003
  start: [3.83, 3.18]
  start_heading_deg: -7.7
  goal: [9.78, 7.58]
- id: train-022/004
  start: [9.38, 0.88]
  start_heading_deg: -37.2
  goal: [5.03, 3.23]
- id: train-022/005
  start: [1.48, 4.88]
  start_heading_deg: -4.9
  goal: [9.38, 4.23]
- id: train-022/006
  start: [8.28, 3.68]
  start_heading_deg: -18.3
  goal: [3.23, 1.88]
- id: train-022/007
  start: [1.58, 8.22]
  start_heading_deg: 41.9
  goal: [1.23, 0.68]
- id: train-022/008
  start: [6.98, 3.83]
  start_heading_deg: -36.7
  goal: [1.28, 0.98]
- id: train-022/009
  start: [7.33, 5.03]
  start_heading_deg: -48.1
  goal: [8.28, 8.03]
- id: train-022/010
  start: [4.03, 9.22]
  start_heading_deg: -109.1
  goal: [0.43, 2.73]
- id: train-022/011
  start: [4.67, 8.53]
  start_heading_deg: -146.8
  goal: [9.18, 3.38]
- id: train-022/012
  start: [2.08, 2.73]
  start_heading_deg: 135.2
  goal: [4.03, 7.88]
- id: train-022/013
  start: [7.73, 7.43]
  start_heading_deg: 119.4
  goal: [2.83, 5.33]
- id: train-022/014
  start: [9.58, 6.83]
  start_heading_deg: 21.6
  goal: [7.33, 2.02]
- id: train-022/015
  start: [6.62, 0.43]
  start_heading_deg: -137.8
  goal: [8.78, 4.42]
- id: train-022/016
  start: [9.58, 5.53]
  start_heading_deg: 136.9
  goal: [7.83, 2.53]
- id: train-022/017
  start: [0.93, 0.78]
  start_heading_deg: -91.1
  goal: [4.03, 8.18]
- id: train-022/018
  start: [7.18, 4.83]
  start_heading_deg: 140.0
  goal: [3.62, 9.28]
- id: train-022/019
  start: [5.93, 9.18]
  start_heading_deg: 175.7
  goal: [6.88, 0.62]
- id: train-022/020
  start: [7.93, 8.08]
  start_heading_deg: 20.4
  goal: [4.67, 4.48]
- id: train-022/021
  start: [5.18, 4.33]
  start_heading_deg: -90.4
  goal: [1.03, 2.53]
- id: train-022/022
  start: [9.73, 8.47]
  start_heading_deg: -79.7
  goal: [4.73, 2.27]
- id: train-022/023
  start: [8.47, 7.88]
  start_heading_deg: 152.6
  goal: [2.88, 2.23]
- id: train-022/024
  start: [4.42, 2.38]
  start_heading_deg: -84.5
  goal: [7.33, 8.43]
