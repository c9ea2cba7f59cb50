# generated: askhelp scenarios generate --style train --seed 101 (scene 16)
format: askhelp-scenario/1
name: train-016
split: train
scene:
  size: [9.7, 10.6]
  wall_height: 2.5
  wall_thickness: 0.15
  floor_color: '#8a8a86'
  wall_color: '#e4e4e0'
  ceiling_color: '#ece6da'
  floor_texture: {kind: planks, color2: '#71716d', scale: 1.0}
  walls:
  - - [0.0, 0.0]
    - [9.7, 0.0]
  - - [5.94, 2.93]
    - [9.7, 2.93]
  - - [0.0, 3.77]
    - [0.87, 3.77]
  - - [2.09, 3.77]
    - [3.41, 3.77]
  - - [4.44, 3.77]
    - [5.94, 3.77]
  - - [0.0, 6.52]
    - [1.13, 6.52]
  - - [2.42, 6.52]
    - [2.8, 6.52]
  - - [5.94, 7.45]
    - [7.77, 7.45]
  - - [8.97, 7.45]
    - [9.7, 7.45]
  - - [2.8, 7.51]
    - [4.36, 7.51]
  - - [5.4, 7.51]
    - [5.94, 7.51]
  - - [0.0, 7.92]
    - [1.33, 7.92]
  - - [2.44, 7.92]
    - [2.8, 7.92]
  - - [0.0, 10.6]
    - [9.7, 10.6]
  - - [0.0, 0.0]
    - [0.0, 10.6]
  - - [2.8, 3.77]
    - [2.8, 4.12]
  - - [2.8, 5.94]
    - [2.8, 10.6]
  - - [2.97, 0.0]
    - [2.97, 3.77]
  - - [5.94, 0.0]
    - [5.94, 0.31]
  - - [5.94, 1.42]
    - [5.94, 4.43]
  - - [5.94, 6.54]
    - [5.94, 8.93]
  - - [5.94, 10.09]
    - [5.94, 10.6]
  - - [9.7, 0.0]
    - [9.7, 10.6]
  obstacles:
  - shape: box
    center: [9.37, 9.51]
    size: [1.72, 0.45, 1.5]
    yaw_deg: 90.6
    color: '#4a3526'
  - shape: box
    center: [7.04, 2.41]
    size: [1.68, 0.84, 0.82]
    yaw_deg: -1.2
    color: '#5c3b24'
  - shape: box
    center: [3.65, 7.23]
    size: [0.82, 0.34, 1.99]
    yaw_deg: -2.5
    color: '#8f3b2e'
  - shape: box
    center: [0.51, 9.15]
    size: [1.99, 0.8, 0.79]
    yaw_deg: 91.2
    color: '#8c6d4f'
  - shape: box
    center: [4.88, 1.14]
    size: [0.49, 0.49, 0.9]
    yaw_deg: 155.4
    color: '#5a6270'
  - shape: box
    center: [3.66, 2.59]
    size: [0.52, 0.5, 0.87]
    yaw_deg: 149.9
    color: '#8f3b2e'
  - shape: box
    center: [3.26, 1.25]
    size: [1.13, 0.36, 1.22]
    yaw_deg: 91.2
    color: '#6b4f3a'
  - shape: box
    center: [5.24, 2.8]
    size: [0.54, 0.52, 0.98]
    yaw_deg: 90.6
    color: '#3f2f25'
episodes:
- id: train-016/000
  start: [5.43, 5.73]
  start_heading_deg: 154.3
  goal: [3.28, 8.18]
- id: train-016/001
  start: [7.38, 8.53]
  start_heading_deg: 119.5
  goal: [3.53, 4.83]
- id: train-016/002
  start: [1.58, 2.18]
  start_heading_deg: 127.1
  goal: [4.78, 4.33]
- id: train-016/003
  start: [1.48, 8.22]
  start_heading_deg: 32.4
  goal: [7.43, 4.28]
- id: train-016/004
  start: [6.62, 4.28]
  start_heading_deg: -121.3
  goal: [0.62, 1.58]
- id: train-016/005
  start: [5.43, 5.83]
  start_heading_deg: 55.5
  goal: [6.68, 9.28]
- id: train-016/006
  start: [7.08, 8.68]
  start_heading_deg: 152.6
  goal: [0.68, 5.58]
- id: train-016/007
  start: [8.33, 5.43]
  start_heading_deg: 77.2
  goal: [5.08, 6.53]
- id: train-016/008
  start: [5.03, 1.98]
  start_heading_deg: 20.6
  goal: [0.73, 7.12]
- id: train-016/009
  start: [8.43, 6.98]
  start_heading_deg: -98.3
  goal: [1.68, 7.93]
- id: train-016/010
  start: [1.48, 6.03]
  start_heading_deg: -171.3
  goal: [5.38, 8.28]
- id: train-016/011
  start: [7.83, 8.03]
  start_heading_deg: -38.0
  goal: [1.62, 4.67]
- id: train-016/012
  start: [7.18, 5.53]
  start_heading_deg: 33.8
  goal: [5.18, 8.97]
- id: train-016/013
  start: [7.58, 3.53]
  start_heading_deg: -21.9
  goal: [2.43, 9.28]
- id: train-016/014
  start: [3.73, 8.33]
  start_heading_deg: 110.2
  goal: [8.97, 6.58]
- id: train-016/015
  start: [8.18, 7.12]
  start_heading_deg: 105.3
  goal: [4.93, 1.98]
- id: train-016/016
  start: [6.98, 1.58]
  start_heading_deg: 36.8
  goal: [4.78, 4.73]
- id: train-016/017
  start: [2.02, 0.38]
  start_heading_deg: -48.9
  goal: [7.78, 8.53]
- id: train-016/018
  start: [7.73, 0.68]
  start_heading_deg: -90.2
  goal: [3.98, 9.78]
- id: train-016/019
  start: [3.38, 9.73]
  start_heading_deg: 75.0
  goal: [1.53, 0.73]
- id: train-016/020
  start: [7.48, 5.78]
  start_heading_deg: 49.5
  goal: [5.43, 3.33]
- id: train-016/021
  start: [3.23, 8.72]
  start_heading_deg: -10.5
  goal: [0.73, 4.23]
- id: train-016/022
  start: [4.23, 6.38]
  start_heading_deg: 156.6
  goal: [2.02, 7.83]
- id: train-016/023
  start: [8.97, 0.62]
  start_heading_deg: 107.7
  goal: [5.28, 4.12]
- id: train-016/024
  start: [8.72, 2.33]
  start_heading_deg: 23.8
  goal: [7.62, 4.58]
