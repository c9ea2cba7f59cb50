# generated: askhelp scenarios generate --style train --seed 101 (scene 32)
format: askhelp-scenario/1
name: train-032
split: train
scene:
  size: [13.1, 8.4]
  wall_height: 2.5
  wall_thickness: 0.15
  floor_color: '#8a8a86'
  wall_color: '#cfd8cc'
  ceiling_color: '#f7f7f7'
  floor_texture: {kind: checker, color2: '#71716d', scale: 1.0}
  wall_texture: {kind: noise, color2: '#a9b1a7', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [13.1, 0.0]
  - - [0.0, 4.02]
    - [0.95, 4.02]
  - - [2.02, 4.02]
    - [4.3, 4.02]
  - - [5.53, 4.02]
    - [6.24, 4.02]
  - - [7.98, 4.02]
    - [8.57, 4.02]
  - - [8.57, 4.23]
    - [10.45, 4.23]
  - - [11.52, 4.23]
    - [13.1, 4.23]
  - - [0.0, 8.4]
    - [13.1, 8.4]
  - - [0.0, 0.0]
    - [0.0, 8.4]
  - - [3.08, 0.0]
    - [3.08, 4.02]
  - - [3.8, 4.02]
    - [3.8, 6.61]
  - - [3.8, 7.74]
    - [3.8, 8.4]
  - - [5.9, 0.0]
    - [5.9, 1.86]
  - - [5.9, 3.0]
    - [5.9, 4.02]
  - - [8.57, 0.0]
    - [8.57, 5.76]
  - - [8.57, 7.01]
    - [8.57, 8.4]
  - - [13.1, 0.0]
    - [13.1, 8.4]
  obstacles:
  - shape: box
    center: [12.84, 5.99]
    size: [1.17, 0.31, 1.32]
    yaw_deg: 90.2
    color: '#3d5a40'
  - shape: box
    center: [9.69, 5.51]
    size: [0.89, 0.79, 0.77]
    yaw_deg: 170.0
    color: '#a67b5b'
  - shape: cylinder
    center: [7.14, 5.78]
    radius: 0.16
    height: 0.56
    color: '#4a3526'
  - shape: cylinder
    center: [7.22, 7.29]
    radius: 0.17
    height: 0.97
    color: '#5c3b24'
  - shape: cylinder
    center: [4.42, 7.94]
    radius: 0.15
    height: 1.18
    color: '#7b4a2a'
  - shape: box
    center: [1.22, 7.39]
    size: [0.86, 0.7, 0.74]
    yaw_deg: 25.1
    color: '#4a3526'
  - shape: box
    center: [3.88, 1.14]
    size: [2.04, 1.39, 0.55]
    yaw_deg: 87.2
    color: '#5a6270'
  - shape: box
    center: [1.11, 1.44]
    size: [0.48, 0.47, 1.0]
    yaw_deg: 8.0
    color: '#5a6270'
episodes:
- id: train-032/000
  start: [6.18, 6.12]
  start_heading_deg: -69.2
  goal: [9.33, 4.78]
- id: train-032/001
  start: [6.33, 7.28]
  start_heading_deg: 100.5
  goal: [10.83, 1.28]
- id: train-032/002
  start: [6.48, 3.58]
  start_heading_deg: -67.2
  goal: [4.98, 3.48]
- id: train-032/003
  start: [1.58, 4.17]
  start_heading_deg: 151.3
  goal: [8.12, 5.28]
- id: train-032/004
  start: [3.98, 2.98]
  start_heading_deg: -86.3
  goal: [10.78, 2.73]
- id: train-032/005
  start: [8.22, 3.08]
  start_heading_deg: -149.0
  goal: [2.27, 4.48]
- id: train-032/006
  start: [10.08, 0.73]
  start_heading_deg: -177.6
  goal: [7.73, 7.53]
- id: train-032/007
  start: [10.43, 2.23]
  start_heading_deg: 81.8
  goal: [3.88, 2.62]
- id: train-032/008
  start: [12.78, 6.88]
  start_heading_deg: -145.4
  goal: [2.68, 4.58]
- id: train-032/009
  start: [8.03, 1.68]
  start_heading_deg: 170.8
  goal: [12.33, 5.28]
- id: train-032/010
  start: [1.68, 2.43]
  start_heading_deg: -57.4
  goal: [6.58, 5.53]
- id: train-032/011
  start: [1.93, 3.62]
  start_heading_deg: -32.2
  goal: [10.48, 5.83]
- id: train-032/012
  start: [0.58, 5.73]
  start_heading_deg: -160.0
  goal: [5.43, 3.58]
- id: train-032/013
  start: [7.33, 3.93]
  start_heading_deg: -12.7
  goal: [11.12, 5.58]
- id: train-032/014
  start: [10.73, 5.43]
  start_heading_deg: 178.7
  goal: [9.38, 3.43]
- id: train-032/015
  start: [7.83, 7.18]
  start_heading_deg: 107.0
  goal: [0.62, 1.23]
- id: train-032/016
  start: [3.38, 4.48]
  start_heading_deg: -126.4
  goal: [11.48, 6.68]
- id: train-032/017
  start: [3.08, 4.38]
  start_heading_deg: -154.4
  goal: [12.68, 7.08]
- id: train-032/018
  start: [11.93, 8.03]
  start_heading_deg: -52.5
  goal: [12.78, 2.58]
- id: train-032/019
  start: [1.88, 5.12]
  start_heading_deg: 69.2
  goal: [6.33, 6.38]
- id: train-032/020
  start: [5.73, 4.88]
  start_heading_deg: 96.4
  goal: [0.58, 5.38]
- id: train-032/021
  start: [1.53, 2.12]
  start_heading_deg: 87.9
  goal: [10.08, 6.78]
- id: train-032/022
  start: [1.23, 3.53]
  start_heading_deg: -18.5
  goal: [8.93, 5.88]
- id: train-032/023
  start: [12.43, 3.08]
  start_heading_deg: 8.9
  goal: [12.33, 7.43]
- id: train-032/024
  start: [5.03, 1.78]
  start_heading_deg: 38.3
  goal: [6.12, 4.67]
