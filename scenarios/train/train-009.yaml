# generated: askhelp scenarios generate --style train --seed 101 (scene 9)
format: askhelp-scenario/1
name: train-009
split: train
scene:
  size: [11.3, 10.8]
  wall_height: 2.5
  wall_thickness: 0.15
  floor_color: '#6e4b33'
  wall_color: '#efe4cf'
  ceiling_color: '#f2efe8'
  floor_texture: {kind: planks, color2: '#81583c', scale: 1.0}
  wall_texture: {kind: stripes, color2: '#c3baa9', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [11.3, 0.0]
  - - [0.0, 4.86]
    - [0.38, 4.86]
  - - [1.59, 4.86]
    - [4.57, 4.86]
  - - [5.84, 4.86]
    - [9.02, 4.86]
  - - [10.16, 4.86]
    - [11.3, 4.86]
  - - [0.0, 7.51]
    - [0.4, 7.51]
  - - [1.69, 7.51]
    - [4.26, 7.51]
  - - [4.26, 7.57]
    - [5.1, 7.57]
  - - [6.34, 7.57]
    - [7.44, 7.57]
  - - [7.44, 7.67]
    - [8.33, 7.67]
  - - [9.45, 7.67]
    - [11.3, 7.67]
  - - [0.0, 10.8]
    - [11.3, 10.8]
  - - [0.0, 0.0]
    - [0.0, 10.8]
  - - [2.9, 0.0]
    - [2.9, 0.42]
  - - [2.9, 1.62]
    - [2.9, 4.86]
  - - [4.26, 4.86]
    - [4.26, 8.16]
  - - [4.26, 9.39]
    - [4.26, 10.8]
  - - [6.24, 0.0]
    - [6.24, 2.84]
  - - [6.24, 4.01]
    - [6.24, 4.86]
  - - [7.44, 4.86]
    - [7.44, 8.03]
  - - [7.44, 9.13]
    - [7.44, 10.8]
  - - [11.3, 0.0]
    - [11.3, 10.8]
  obstacles:
  - shape: cylinder
    center: [9.68, 10.37]
    radius: 0.26
    height: 0.55
    color: '#8f3b2e'
  - shape: box
    center: [5.99, 8.79]
    size: [0.54, 0.54, 0.86]
    yaw_deg: 99.2
    color: '#a67b5b'
  - shape: box
    center: [5.53, 10.28]
    size: [2.05, 0.84, 0.76]
    yaw_deg: 0.9
    color: '#4a3526'
  - shape: box
    center: [7.15, 5.92]
    size: [1.39, 0.37, 1.8]
    yaw_deg: 90.5
    color: '#8f3b2e'
  - shape: box
    center: [4.57, 6.44]
    size: [1.14, 0.4, 1.29]
    yaw_deg: 90.2
    color: '#3f2f25'
  - shape: box
    center: [1.56, 9.67]
    size: [1.3, 0.9, 0.76]
    yaw_deg: 35.0
    color: '#7b4a2a'
  - shape: box
    center: [0.28, 8.72]
    size: [0.86, 0.34, 1.44]
    yaw_deg: 90.4
    color: '#7b4a2a'
  - shape: box
    center: [2.51, 6.4]
    size: [1.19, 0.86, 0.76]
    yaw_deg: 54.7
    color: '#7b4a2a'
  - shape: box
    center: [8.16, 2.21]
    size: [1.26, 0.9, 0.74]
    yaw_deg: 16.5
    color: '#8f3b2e'
  - shape: box
    center: [4.78, 0.83]
    size: [1.93, 1.45, 0.56]
    yaw_deg: -2.8
    color: '#4a3526'
  - shape: box
    center: [2.62, 2.47]
    size: [0.85, 0.35, 1.73]
    yaw_deg: 89.1
    color: '#7b4a2a'
episodes:
- id: train-009/000
  start: [5.48, 8.53]
  start_heading_deg: -161.4
  goal: [9.47, 3.88]
- id: train-009/001
  start: [8.28, 9.28]
  start_heading_deg: -25.0
  goal: [3.48, 5.73]
- id: train-009/002
  start: [10.53, 2.43]
  start_heading_deg: 52.7
  goal: [3.03, 9.73]
- id: train-009/003
  start: [6.23, 5.83]
  start_heading_deg: -161.0
  goal: [10.28, 7.18]
- id: train-009/004
  start: [10.98, 3.08]
  start_heading_deg: -78.1
  goal: [2.43, 9.28]
- id: train-009/005
  start: [5.62, 6.18]
  start_heading_deg: 174.2
  goal: [8.68, 6.88]
- id: train-009/006
  start: [9.28, 1.83]
  start_heading_deg: -20.1
  goal: [3.58, 1.83]
- id: train-009/007
  start: [6.12, 3.48]
  start_heading_deg: -140.6
  goal: [6.68, 5.83]
- id: train-009/008
  start: [10.73, 3.28]
  start_heading_deg: 154.6
  goal: [10.93, 10.48]
- id: train-009/009
  start: [5.93, 4.08]
  start_heading_deg: -15.3
  goal: [10.93, 10.03]
- id: train-009/010
  start: [1.98, 6.83]
  start_heading_deg: 36.8
  goal: [9.08, 5.53]
- id: train-009/011
  start: [10.08, 5.28]
  start_heading_deg: 87.8
  goal: [2.23, 8.38]
- id: train-009/012
  start: [3.93, 9.73]
  start_heading_deg: 59.9
  goal: [0.83, 5.62]
- id: train-009/013
  start: [7.68, 3.28]
  start_heading_deg: -2.8
  goal: [8.22, 9.88]
- id: train-009/014
  start: [5.68, 7.08]
  start_heading_deg: -62.9
  goal: [0.78, 5.98]
- id: train-009/015
  start: [6.73, 1.58]
  start_heading_deg: 118.2
  goal: [1.03, 6.38]
- id: train-009/016
  start: [2.48, 8.12]
  start_heading_deg: 59.6
  goal: [8.93, 3.18]
- id: train-009/017
  start: [0.93, 3.33]
  start_heading_deg: -133.1
  goal: [5.93, 7.58]
- id: train-009/018
  start: [4.88, 5.33]
  start_heading_deg: 171.5
  goal: [3.28, 9.88]
- id: train-009/019
  start: [3.48, 4.48]
  start_heading_deg: -116.2
  goal: [6.12, 9.47]
- id: train-009/020
  start: [1.03, 4.33]
  start_heading_deg: -3.2
  goal: [5.88, 6.23]
- id: train-009/021
  start: [5.48, 7.73]
  start_heading_deg: 154.1
  goal: [7.83, 6.23]
- id: train-009/022
  start: [4.48, 2.93]
  start_heading_deg: 96.2
  goal: [0.78, 6.43]
- id: train-009/023
  start: [3.23, 4.23]
  start_heading_deg: -158.9
  goal: [8.68, 5.28]
- id: train-009/024
  start: [6.23, 8.22]
  start_heading_deg: 137.1
  goal: [2.18, 4.12]
