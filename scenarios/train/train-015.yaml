# generated: askhelp scenarios generate --style train --seed 101 (scene 15)
format: askhelp-scenario/1
name: train-015
split: train
scene:
  size: [12.3, 7.6]
  wall_height: 2.5
  wall_thickness: 0.15
  floor_color: '#8a8a86'
  wall_color: '#e6d8c3'
  ceiling_color: '#ece6da'
  floor_texture: {kind: planks, color2: '#71716d', scale: 1.0}
  walls:
  - - [0.0, 0.0]
    - [12.3, 0.0]
  - - [8.51, 2.83]
    - [12.3, 2.83]
  - - [0.0, 3.87]
    - [3.92, 3.87]
  - - [5.27, 4.68]
    - [6.49, 4.68]
  - - [7.72, 4.68]
    - [8.51, 4.68]
  - - [0.0, 7.6]
    - [12.3, 7.6]
  - - [0.0, 0.0]
    - [0.0, 7.6]
  - - [3.92, 0.0]
    - [3.92, 1.01]
  - - [3.92, 2.19]
    - [3.92, 4.19]
  - - [3.92, 5.2]
    - [3.92, 7.6]
  - - [5.27, 0.0]
    - [5.27, 0.72]
  - - [5.27, 4.31]
    - [5.27, 5.26]
  - - [5.27, 6.49]
    - [5.27, 7.6]
  - - [8.51, 0.0]
    - [8.51, 1.0]
  - - [8.51, 2.0]
    - [8.51, 5.07]
  - - [8.51, 6.35]
    - [8.51, 7.6]
  - - [12.3, 0.0]
    - [12.3, 7.6]
  obstacles:
  - shape: box
    center: [12.01, 5.49]
    size: [1.5, 0.37, 1.58]
    yaw_deg: 91.0
    color: '#5a6270'
  - shape: box
    center: [10.59, 4.88]
    size: [0.49, 0.48, 0.98]
    yaw_deg: 154.9
    color: '#a67b5b'
  - shape: cylinder
    center: [7.15, 5.86]
    radius: 0.2
    height: 0.79
    color: '#5a6270'
  - shape: cylinder
    center: [7.25, 7.02]
    radius: 0.16
    height: 1.06
    color: '#4a3526'
  - shape: cylinder
    center: [6.16, 3.94]
    radius: 0.29
    height: 1.14
    color: '#8c6d4f'
  - shape: cylinder
    center: [7.44, 1.39]
    radius: 0.23
    height: 0.55
    color: '#6b4f3a'
  - shape: box
    center: [8.19, 4.02]
    size: [0.83, 0.42, 1.2]
    yaw_deg: 88.2
    color: '#6b4f3a'
  - shape: box
    center: [0.57, 5.95]
    size: [2.11, 0.93, 0.88]
    yaw_deg: 91.1
    color: '#5a6270'
  - shape: box
    center: [1.95, 2.41]
    size: [1.38, 0.97, 0.75]
    yaw_deg: 139.4
    color: '#3f2f25'
episodes:
- id: train-015/000
  start: [7.08, 5.12]
  start_heading_deg: -7.7
  goal: [3.43, 2.83]
- id: train-015/001
  start: [11.38, 1.18]
  start_heading_deg: 17.3
  goal: [9.43, 5.18]
- id: train-015/002
  start: [9.93, 5.58]
  start_heading_deg: 72.2
  goal: [6.93, 1.58]
- id: train-015/003
  start: [2.83, 1.83]
  start_heading_deg: -171.3
  goal: [3.33, 5.18]
- id: train-015/004
  start: [10.28, 3.73]
  start_heading_deg: -130.9
  goal: [4.28, 2.48]
- id: train-015/005
  start: [9.62, 4.48]
  start_heading_deg: -117.7
  goal: [5.93, 1.12]
- id: train-015/006
  start: [11.83, 3.18]
  start_heading_deg: -177.2
  goal: [10.98, 0.43]
- id: train-015/007
  start: [9.18, 3.33]
  start_heading_deg: 83.5
  goal: [2.58, 0.68]
- id: train-015/008
  start: [2.98, 3.12]
  start_heading_deg: 16.6
  goal: [4.48, 5.73]
- id: train-015/009
  start: [9.62, 1.88]
  start_heading_deg: 10.6
  goal: [9.47, 5.78]
- id: train-015/010
  start: [9.22, 4.78]
  start_heading_deg: -13.5
  goal: [0.43, 1.88]
- id: train-015/011
  start: [9.38, 4.53]
  start_heading_deg: 22.0
  goal: [4.28, 4.78]
- id: train-015/012
  start: [10.53, 7.12]
  start_heading_deg: -99.9
  goal: [7.93, 7.28]
- id: train-015/013
  start: [8.88, 7.03]
  start_heading_deg: 25.2
  goal: [1.38, 6.83]
- id: train-015/014
  start: [9.83, 6.98]
  start_heading_deg: 137.7
  goal: [11.43, 2.08]
- id: train-015/015
  start: [2.18, 0.93]
  start_heading_deg: 122.7
  goal: [1.33, 7.12]
- id: train-015/016
  start: [8.88, 3.48]
  start_heading_deg: 112.4
  goal: [1.98, 5.53]
- id: train-015/017
  start: [11.78, 1.58]
  start_heading_deg: 124.2
  goal: [8.88, 6.33]
- id: train-015/018
  start: [10.93, 4.48]
  start_heading_deg: 176.9
  goal: [1.62, 1.07]
- id: train-015/019
  start: [0.58, 2.73]
  start_heading_deg: -114.4
  goal: [1.83, 5.43]
- id: train-015/020
  start: [9.47, 0.43]
  start_heading_deg: -58.1
  goal: [2.98, 0.62]
- id: train-015/021
  start: [9.22, 3.73]
  start_heading_deg: 171.0
  goal: [5.78, 0.68]
- id: train-015/022
  start: [4.93, 3.33]
  start_heading_deg: 147.2
  goal: [10.18, 3.18]
- id: train-015/023
  start: [7.62, 6.48]
  start_heading_deg: -45.0
  goal: [11.53, 0.33]
- id: train-015/024
  start: [3.43, 6.73]
  start_heading_deg: 151.2
  goal: [10.58, 2.18]
