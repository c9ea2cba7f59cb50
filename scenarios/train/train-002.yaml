# generated: askhelp scenarios generate --style train --seed 101 (scene 2)
format: askhelp-scenario/1
name: train-002
split: train
scene:
  size: [11.2, 7.3]
  wall_height: 2.5
  wall_thickness: 0.15
  floor_color: '#8b5a2b'
  wall_color: '#efe4cf'
  ceiling_color: '#f2efe8'
  floor_texture: {kind: noise, color2: '#a46a32', scale: 1.0}
  walls:
  - - [0.0, 0.0]
    - [11.2, 0.0]
  - - [0.0, 2.72]
    - [2.83, 2.72]
  - - [4.08, 2.72]
    - [4.45, 2.72]
  - - [4.45, 3.66]
    - [4.95, 3.66]
  - - [6.07, 3.66]
    - [11.2, 3.66]
  - - [0.0, 4.33]
    - [1.97, 4.33]
  - - [2.99, 4.33]
    - [4.45, 4.33]
  - - [0.0, 7.3]
    - [11.2, 7.3]
  - - [0.0, 0.0]
    - [0.0, 7.3]
  - - [4.45, 0.0]
    - [4.45, 5.21]
  - - [4.45, 6.49]
    - [4.45, 7.3]
  - - [7.17, 3.66]
    - [7.17, 4.85]
  - - [7.17, 5.93]
    - [7.17, 7.3]
  - - [7.56, 0.0]
    - [7.56, 1.36]
  - - [7.56, 2.48]
    - [7.56, 3.66]
  - - [11.2, 0.0]
    - [11.2, 7.3]
  obstacles:
  - shape: box
    center: [5.68, 7.03]
    size: [0.85, 0.32, 1.99]
    yaw_deg: -2.6
    color: '#8c6d4f'
  - shape: cylinder
    center: [5.72, 5.2]
    radius: 0.26
    height: 0.74
    color: '#7b4a2a'
  - shape: box
    center: [8.11, 0.47]
    size: [0.54, 0.48, 0.96]
    yaw_deg: 167.1
    color: '#5a6270'
  - shape: box
    center: [10.43, 2.54]
    size: [0.51, 0.46, 0.88]
    yaw_deg: 90.1
    color: '#3d5a40'
  - shape: cylinder
    center: [10.15, 1.4]
    radius: 0.26
    height: 0.85
    color: '#a67b5b'
  - shape: box
    center: [0.98, 5.5]
    size: [0.54, 0.5, 0.91]
    yaw_deg: 111.9
    color: '#5a6270'
  - shape: box
    center: [1.91, 6.12]
    size: [0.46, 0.48, 0.93]
    yaw_deg: 148.4
    color: '#a67b5b'
  - shape: box
    center: [3.18, 6.69]
    size: [0.51, 0.46, 0.97]
    yaw_deg: 143.2
    color: '#5a6270'
  - shape: box
    center: [1.35, 0.57]
    size: [1.7, 0.94, 0.87]
    yaw_deg: -0.5
    color: '#4a3526'
episodes:
- id: train-002/000
  start: [8.53, 2.88]
  start_heading_deg: -124.4
  goal: [4.03, 5.18]
- id: train-002/001
  start: [4.17, 5.48]
  start_heading_deg: 53.0
  goal: [5.08, 1.88]
- id: train-002/002
  start: [1.68, 3.43]
  start_heading_deg: 33.8
  goal: [0.43, 6.88]
- id: train-002/003
  start: [2.08, 2.23]
  start_heading_deg: -0.9
  goal: [4.88, 6.33]
- id: train-002/004
  start: [9.58, 1.93]
  start_heading_deg: -60.3
  goal: [8.58, 4.98]
- id: train-002/005
  start: [8.88, 6.12]
  start_heading_deg: -73.0
  goal: [9.78, 2.73]
- id: train-002/006
  start: [4.98, 2.38]
  start_heading_deg: 27.6
  goal: [0.93, 1.83]
- id: train-002/007
  start: [3.68, 1.03]
  start_heading_deg: 37.0
  goal: [6.78, 6.28]
- id: train-002/008
  start: [9.12, 3.18]
  start_heading_deg: 132.7
  goal: [10.88, 6.73]
- id: train-002/009
  start: [5.53, 1.48]
  start_heading_deg: 37.1
  goal: [2.18, 2.18]
- id: train-002/010
  start: [5.33, 0.38]
  start_heading_deg: 122.0
  goal: [10.73, 1.73]
- id: train-002/011
  start: [3.33, 5.98]
  start_heading_deg: -75.2
  goal: [4.83, 0.53]
- id: train-002/012
  start: [8.83, 5.62]
  start_heading_deg: -79.4
  goal: [5.73, 1.73]
- id: train-002/013
  start: [6.58, 1.93]
  start_heading_deg: -65.7
  goal: [7.88, 6.08]
- id: train-002/014
  start: [8.18, 2.12]
  start_heading_deg: 164.0
  goal: [9.83, 6.68]
- id: train-002/015
  start: [2.83, 1.62]
  start_heading_deg: -141.3
  goal: [4.17, 6.18]
- id: train-002/016
  start: [7.98, 5.18]
  start_heading_deg: 59.1
  goal: [1.78, 3.12]
- id: train-002/017
  start: [3.08, 3.62]
  start_heading_deg: -56.3
  goal: [3.73, 6.18]
- id: train-002/018
  start: [4.08, 3.28]
  start_heading_deg: -91.1
  goal: [4.93, 3.08]
- id: train-002/019
  start: [3.68, 3.58]
  start_heading_deg: -45.2
  goal: [8.72, 2.02]
- id: train-002/020
  start: [3.53, 0.88]
  start_heading_deg: 27.6
  goal: [5.43, 5.62]
- id: train-002/021
  start: [9.73, 2.43]
  start_heading_deg: 109.9
  goal: [10.78, 5.68]
- id: train-002/022
  start: [5.83, 1.98]
  start_heading_deg: -98.5
  goal: [0.58, 2.27]
- id: train-002/023
  start: [2.48, 3.53]
  start_heading_deg: -3.2
  goal: [5.98, 4.53]
- id: train-002/024
  start: [5.98, 2.62]
  start_heading_deg: 160.7
  goal: [0.38, 1.73]
