# generated: askhelp scenarios generate --style train --seed 101 (scene 34)
format: askhelp-scenario/1
name: train-034
split: train
scene:
  size: [10.2, 7.1]
  wall_height: 2.5
  wall_thickness: 0.15
  floor_color: '#a0785a'
  wall_color: '#efe4cf'
  ceiling_color: '#f2efe8'
  floor_texture: {kind: noise, color2: '#836249', scale: 1.0}
  walls:
  - - [0.0, 0.0]
    - [10.2, 0.0]
  - - [6.45, 3.37]
    - [10.2, 3.37]
  - - [0.0, 4.23]
    - [2.86, 4.23]
  - - [4.05, 4.23]
    - [4.83, 4.23]
  - - [0.0, 7.1]
    - [10.2, 7.1]
  - - [0.0, 0.0]
    - [0.0, 7.1]
  - - [4.83, 0.0]
    - [4.83, 0.38]
  - - [4.83, 1.65]
    - [4.83, 5.23]
  - - [4.83, 6.3]
    - [4.83, 7.1]
  - - [6.45, 0.0]
    - [6.45, 1.07]
  - - [6.45, 2.33]
    - [6.45, 4.94]
  - - [6.45, 6.03]
    - [6.45, 7.1]
  - - [10.2, 0.0]
    - [10.2, 7.1]
  obstacles:
  - shape: box
    center: [9.74, 4.13]
    size: [0.45, 0.49, 0.86]
    yaw_deg: 24.6
    color: '#a67b5b'
  - shape: cylinder
    center: [8.6, 2.61]
    radius: 0.26
    height: 1.09
    color: '#5c3b24'
  - shape: cylinder
    center: [9.1, 0.71]
    radius: 0.21
    height: 0.55
    color: '#6b4f3a'
  - shape: box
    center: [7.51, 1.46]
    size: [0.49, 0.54, 0.86]
    yaw_deg: 170.5
    color: '#7b4a2a'
  - shape: box
    center: [2.4, 5.14]
    size: [0.85, 0.86, 0.76]
    yaw_deg: 47.8
    color: '#8c6d4f'
episodes:
- id: train-034/000
  start: [8.12, 2.18]
  start_heading_deg: -84.4
  goal: [7.23, 3.93]
- id: train-034/001
  start: [6.98, 5.33]
  start_heading_deg: -68.0
  goal: [9.33, 2.18]
- id: train-034/002
  start: [7.83, 3.03]
  start_heading_deg: -76.2
  goal: [5.23, 5.68]
- id: train-034/003
  start: [6.98, 6.12]
  start_heading_deg: -129.1
  goal: [8.43, 0.68]
- id: train-034/004
  start: [8.08, 4.67]
  start_heading_deg: -61.4
  goal: [1.62, 3.83]
- id: train-034/005
  start: [5.68, 3.12]
  start_heading_deg: 177.0
  goal: [2.33, 0.83]
- id: train-034/006
  start: [6.08, 5.33]
  start_heading_deg: -99.2
  goal: [8.97, 1.28]
- id: train-034/007
  start: [8.33, 1.88]
  start_heading_deg: -163.6
  goal: [2.68, 5.78]
- id: train-034/008
  start: [0.43, 6.48]
  start_heading_deg: 115.0
  goal: [0.93, 3.28]
- id: train-034/009
  start: [7.93, 6.53]
  start_heading_deg: 5.4
  goal: [4.17, 3.12]
- id: train-034/010
  start: [4.33, 3.48]
  start_heading_deg: -8.6
  goal: [7.38, 6.38]
- id: train-034/011
  start: [1.12, 6.73]
  start_heading_deg: 17.3
  goal: [1.78, 0.62]
- id: train-034/012
  start: [3.73, 2.62]
  start_heading_deg: 8.0
  goal: [7.93, 4.17]
- id: train-034/013
  start: [3.03, 3.08]
  start_heading_deg: -132.7
  goal: [5.23, 1.88]
- id: train-034/014
  start: [0.78, 5.83]
  start_heading_deg: 127.9
  goal: [1.28, 3.62]
- id: train-034/015
  start: [0.88, 2.43]
  start_heading_deg: -172.9
  goal: [1.78, 5.93]
- id: train-034/016
  start: [8.38, 4.12]
  start_heading_deg: -32.0
  goal: [0.62, 2.58]
- id: train-034/017
  start: [8.18, 1.78]
  start_heading_deg: 30.2
  goal: [4.83, 5.58]
- id: train-034/018
  start: [8.28, 0.43]
  start_heading_deg: -23.3
  goal: [4.38, 0.53]
- id: train-034/019
  start: [1.12, 1.78]
  start_heading_deg: 73.6
  goal: [8.83, 3.78]
- id: train-034/020
  start: [3.28, 3.28]
  start_heading_deg: 11.6
  goal: [6.88, 1.38]
- id: train-034/021
  start: [7.88, 0.33]
  start_heading_deg: 138.8
  goal: [0.58, 6.23]
- id: train-034/022
  start: [8.88, 5.58]
  start_heading_deg: 91.5
  goal: [6.12, 2.12]
- id: train-034/023
  start: [1.18, 0.62]
  start_heading_deg: 140.5
  goal: [3.08, 1.12]
- id: train-034/024
  start: [2.23, 0.98]
  start_heading_deg: 6.6
  goal: [8.12, 5.43]
