# generated: askhelp scenarios generate --style train --seed 101 (scene 6)
format: askhelp-scenario/1
name: train-006
split: train
scene:
  size: [13.2, 10.3]
  wall_height: 2.5
  wall_thickness: 0.15
  floor_color: '#7a4e2d'
  wall_color: '#e4e4e0'
  ceiling_color: '#f2efe8'
  floor_texture: {kind: noise, color2: '#8f5c35', scale: 1.0}
  walls:
  - - [0.0, 0.0]
    - [13.2, 0.0]
  - - [0.0, 3.51]
    - [0.82, 3.51]
  - - [2.6, 3.51]
    - [5.9, 3.51]
  - - [7.21, 4.06]
    - [11.54, 4.06]
  - - [12.81, 4.06]
    - [13.2, 4.06]
  - - [0.0, 6.91]
    - [0.3, 6.91]
  - - [1.43, 6.91]
    - [2.97, 6.91]
  - - [2.97, 7.53]
    - [5.9, 7.53]
  - - [7.21, 7.68]
    - [13.2, 7.68]
  - - [0.0, 10.3]
    - [13.2, 10.3]
  - - [0.0, 0.0]
    - [0.0, 10.3]
  - - [2.97, 3.51]
    - [2.97, 8.23]
  - - [2.97, 9.76]
    - [2.97, 10.3]
  - - [2.98, 0.0]
    - [2.98, 3.51]
  - - [5.9, 0.0]
    - [5.9, 0.44]
  - - [5.9, 2.89]
    - [5.9, 4.34]
  - - [5.9, 5.35]
    - [5.9, 8.56]
  - - [5.9, 9.68]
    - [5.9, 10.3]
  - - [7.21, 0.0]
    - [7.21, 1.89]
  - - [7.21, 3.16]
    - [7.21, 5.01]
  - - [7.21, 6.12]
    - [7.21, 8.48]
  - - [7.21, 9.58]
    - [7.21, 10.3]
  - - [10.13, 4.06]
    - [10.13, 4.97]
  - - [10.13, 7.34]
    - [10.13, 7.68]
  - - [10.38, 0.0]
    - [10.38, 1.57]
  - - [10.38, 2.58]
    - [10.38, 4.06]
  - - [13.2, 0.0]
    - [13.2, 10.3]
  obstacles:
  - shape: cylinder
    center: [6.46, 3.16]
    radius: 0.17
    height: 0.56
    color: '#8f3b2e'
  - shape: box
    center: [12.69, 9.18]
    size: [1.89, 0.8, 0.85]
    yaw_deg: 87.2
    color: '#8f3b2e'
  - shape: box
    center: [8.53, 5.96]
    size: [0.54, 0.54, 0.91]
    yaw_deg: 2.4
    color: '#6b4f3a'
  - shape: cylinder
    center: [8.51, 7.29]
    radius: 0.17
    height: 0.7
    color: '#8c6d4f'
  - shape: box
    center: [8.72, 0.54]
    size: [2.19, 0.86, 0.81]
    yaw_deg: -0.4
    color: '#a67b5b'
  - shape: box
    center: [0.9, 8.4]
    size: [0.48, 0.47, 0.93]
    yaw_deg: 94.2
    color: '#8f3b2e'
  - shape: box
    center: [2.43, 5.53]
    size: [2.17, 0.88, 0.82]
    yaw_deg: 91.0
    color: '#3d5a40'
  - shape: box
    center: [2.71, 2.22]
    size: [1.26, 0.33, 1.48]
    yaw_deg: 92.7
    color: '#5a6270'
episodes:
- id: train-006/000
  start: [10.73, 2.58]
  start_heading_deg: -137.1
  goal: [4.58, 8.28]
- id: train-006/001
  start: [12.03, 2.18]
  start_heading_deg: -48.6
  goal: [6.83, 7.83]
- id: train-006/002
  start: [4.83, 8.68]
  start_heading_deg: 57.5
  goal: [8.53, 2.08]
- id: train-006/003
  start: [11.12, 8.68]
  start_heading_deg: 131.6
  goal: [4.62, 6.18]
- id: train-006/004
  start: [4.48, 6.48]
  start_heading_deg: 65.7
  goal: [12.73, 2.53]
- id: train-006/005
  start: [11.88, 0.38]
  start_heading_deg: -82.7
  goal: [5.28, 1.18]
- id: train-006/006
  start: [4.53, 2.78]
  start_heading_deg: -11.2
  goal: [8.33, 4.83]
- id: train-006/007
  start: [8.28, 2.98]
  start_heading_deg: -92.5
  goal: [7.68, 6.73]
- id: train-006/008
  start: [8.38, 8.88]
  start_heading_deg: -9.6
  goal: [5.58, 1.28]
- id: train-006/009
  start: [6.03, 9.12]
  start_heading_deg: 166.3
  goal: [1.98, 0.73]
- id: train-006/010
  start: [4.73, 0.78]
  start_heading_deg: -37.5
  goal: [11.43, 0.48]
- id: train-006/011
  start: [6.38, 1.33]
  start_heading_deg: 154.8
  goal: [11.68, 0.98]
- id: train-006/012
  start: [12.73, 6.73]
  start_heading_deg: 73.2
  goal: [8.38, 3.03]
- id: train-006/013
  start: [6.53, 7.03]
  start_heading_deg: 60.6
  goal: [2.27, 9.33]
- id: train-006/014
  start: [9.33, 4.88]
  start_heading_deg: 5.1
  goal: [11.68, 8.08]
- id: train-006/015
  start: [5.58, 4.38]
  start_heading_deg: -179.2
  goal: [0.78, 6.43]
- id: train-006/016
  start: [4.83, 8.62]
  start_heading_deg: -124.5
  goal: [3.83, 3.08]
- id: train-006/017
  start: [3.38, 3.98]
  start_heading_deg: -0.5
  goal: [11.62, 9.08]
- id: train-006/018
  start: [6.78, 5.83]
  start_heading_deg: 164.8
  goal: [12.03, 9.18]
- id: train-006/019
  start: [3.33, 6.12]
  start_heading_deg: -26.2
  goal: [1.68, 9.83]
- id: train-006/020
  start: [7.93, 8.28]
  start_heading_deg: 163.9
  goal: [3.88, 3.88]
- id: train-006/021
  start: [2.48, 7.88]
  start_heading_deg: 106.4
  goal: [1.93, 1.58]
- id: train-006/022
  start: [6.58, 1.28]
  start_heading_deg: -34.1
  goal: [11.33, 0.53]
- id: train-006/023
  start: [6.62, 3.62]
  start_heading_deg: -117.9
  goal: [1.38, 8.53]
- id: train-006/024
  start: [3.88, 5.43]
  start_heading_deg: -145.2
  goal: [5.18, 8.97]
