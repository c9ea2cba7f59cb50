# generated: askhelp scenarios generate --style train --seed 101 (scene 20)
format: askhelp-scenario/1
name: train-020
split: train
scene:
  size: [13.8, 7.9]
  wall_height: 2.5
  wall_thickness: 0.15
  floor_color: '#a0785a'
  wall_color: '#efe4cf'
  ceiling_color: '#f2efe8'
  floor_texture: {kind: checker, color2: '#836249', scale: 1.0}
  wall_texture: {kind: stripes, color2: '#c3baa9', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [13.8, 0.0]
  - - [8.27, 2.61]
    - [13.8, 2.61]
  - - [0.0, 3.42]
    - [0.65, 3.42]
  - - [2.67, 3.42]
    - [3.02, 3.42]
  - - [3.02, 3.49]
    - [3.77, 3.49]
  - - [5.14, 3.49]
    - [6.28, 3.49]
  - - [7.56, 3.49]
    - [8.27, 3.49]
  - - [0.0, 5.02]
    - [0.64, 5.02]
  - - [1.94, 5.02]
    - [3.02, 5.02]
  - - [3.02, 5.18]
    - [3.66, 5.18]
  - - [4.72, 5.18]
    - [5.97, 5.18]
  - - [7.08, 5.18]
    - [8.27, 5.18]
  - - [8.27, 5.22]
    - [13.8, 5.22]
  - - [0.0, 7.9]
    - [13.8, 7.9]
  - - [0.0, 0.0]
    - [0.0, 7.9]
  - - [3.02, 0.0]
    - [3.02, 0.7]
  - - [3.02, 2.66]
    - [3.02, 5.86]
  - - [3.02, 7.07]
    - [3.02, 7.9]
  - - [5.63, 5.18]
    - [5.63, 6.24]
  - - [5.63, 7.29]
    - [5.63, 7.9]
  - - [5.64, 0.0]
    - [5.64, 3.49]
  - - [8.27, 0.0]
    - [8.27, 0.51]
  - - [8.27, 1.63]
    - [8.27, 3.81]
  - - [8.27, 4.88]
    - [8.27, 5.63]
  - - [8.27, 6.89]
    - [8.27, 7.9]
  - - [13.8, 0.0]
    - [13.8, 7.9]
  obstacles:
  - shape: box
    center: [13.08, 6.79]
    size: [1.97, 1.22, 0.51]
    yaw_deg: 87.5
    color: '#5c3b24'
  - shape: box
    center: [11.36, 6.25]
    size: [0.49, 0.45, 0.87]
    yaw_deg: 19.6
    color: '#5a6270'
  - shape: cylinder
    center: [8.83, 1.85]
    radius: 0.15
    height: 0.88
    color: '#8c6d4f'
  - shape: box
    center: [6.74, 7.4]
    size: [0.5, 0.49, 0.85]
    yaw_deg: 6.0
    color: '#4a3526'
  - shape: box
    center: [3.68, 7.59]
    size: [1.0, 0.41, 1.41]
    yaw_deg: 1.5
    color: '#3f2f25'
  - shape: box
    center: [0.79, 6.04]
    size: [0.55, 0.53, 0.88]
    yaw_deg: 100.0
    color: '#5a6270'
  - shape: box
    center: [1.63, 7.18]
    size: [0.54, 0.53, 0.95]
    yaw_deg: 70.9
    color: '#5c3b24'
  - shape: cylinder
    center: [0.78, 1.22]
    radius: 0.17
    height: 0.73
    color: '#a67b5b'
episodes:
- id: train-020/000
  start: [7.88, 2.48]
  start_heading_deg: -160.5
  goal: [12.48, 4.12]
- id: train-020/001
  start: [10.18, 3.78]
  start_heading_deg: -115.2
  goal: [4.98, 3.12]
- id: train-020/002
  start: [13.28, 3.53]
  start_heading_deg: 17.3
  goal: [4.73, 0.38]
- id: train-020/003
  start: [6.08, 1.12]
  start_heading_deg: -36.7
  goal: [10.58, 7.03]
- id: train-020/004
  start: [7.12, 1.98]
  start_heading_deg: -53.1
  goal: [4.17, 4.28]
- id: train-020/005
  start: [10.38, 2.23]
  start_heading_deg: -53.4
  goal: [2.68, 2.12]
- id: train-020/006
  start: [3.93, 2.38]
  start_heading_deg: -84.1
  goal: [0.62, 6.73]
- id: train-020/007
  start: [9.28, 2.02]
  start_heading_deg: -28.6
  goal: [10.23, 7.08]
- id: train-020/008
  start: [10.23, 6.73]
  start_heading_deg: 26.4
  goal: [2.27, 4.38]
- id: train-020/009
  start: [4.78, 1.48]
  start_heading_deg: 141.4
  goal: [11.33, 7.08]
- id: train-020/010
  start: [4.38, 3.28]
  start_heading_deg: 23.9
  goal: [7.98, 1.48]
- id: train-020/011
  start: [6.18, 1.93]
  start_heading_deg: -5.4
  goal: [3.73, 0.73]
- id: train-020/012
  start: [2.08, 3.88]
  start_heading_deg: 98.2
  goal: [10.73, 5.78]
- id: train-020/013
  start: [11.78, 4.83]
  start_heading_deg: 165.3
  goal: [1.83, 3.78]
- id: train-020/014
  start: [10.58, 2.93]
  start_heading_deg: -40.1
  goal: [8.58, 1.48]
- id: train-020/015
  start: [12.78, 1.23]
  start_heading_deg: -110.2
  goal: [7.08, 3.88]
- id: train-020/016
  start: [1.98, 5.48]
  start_heading_deg: -32.2
  goal: [6.38, 4.33]
- id: train-020/017
  start: [11.62, 2.12]
  start_heading_deg: -101.0
  goal: [2.53, 2.18]
- id: train-020/018
  start: [2.18, 7.58]
  start_heading_deg: -116.3
  goal: [3.33, 2.78]
- id: train-020/019
  start: [9.53, 0.68]
  start_heading_deg: 174.4
  goal: [4.78, 3.28]
- id: train-020/020
  start: [6.38, 1.83]
  start_heading_deg: -118.1
  goal: [10.38, 4.53]
- id: train-020/021
  start: [9.33, 1.07]
  start_heading_deg: -98.7
  goal: [0.33, 2.83]
- id: train-020/022
  start: [9.68, 3.68]
  start_heading_deg: 62.1
  goal: [9.08, 6.78]
- id: train-020/023
  start: [2.02, 1.78]
  start_heading_deg: 174.6
  goal: [4.17, 5.73]
- id: train-020/024
  start: [1.23, 3.88]
  start_heading_deg: 173.3
  goal: [11.08, 4.42]
