# generated: askhelp scenarios generate --style train --seed 101 (scene 8)
format: askhelp-scenario/1
name: train-008
split: train
scene:
  size: [13.8, 10.4]
  wall_height: 2.5
  wall_thickness: 0.15
  floor_color: '#b5aa98'
  wall_color: '#cfd8cc'
  ceiling_color: '#ece6da'
  floor_texture: {kind: planks, color2: '#948b7c', scale: 1.0}
  wall_texture: {kind: stripes, color2: '#a9b1a7', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [13.8, 0.0]
  - - [8.92, 3.15]
    - [10.08, 3.15]
  - - [11.36, 3.15]
    - [13.8, 3.15]
  - - [0.0, 3.49]
    - [0.64, 3.49]
  - - [2.96, 3.49]
    - [4.28, 3.49]
  - - [5.54, 3.49]
    - [6.01, 3.49]
  - - [6.01, 4.19]
    - [8.92, 4.19]
  - - [0.0, 6.26]
    - [0.38, 6.26]
  - - [2.91, 6.26]
    - [3.27, 6.26]
  - - [3.27, 6.27]
    - [3.93, 6.27]
  - - [5.02, 6.27]
    - [6.01, 6.27]
  - - [6.01, 7.73]
    - [6.77, 7.73]
  - - [7.97, 7.73]
    - [11.8, 7.73]
  - - [12.8, 7.73]
    - [13.8, 7.73]
  - - [0.0, 7.76]
    - [1.19, 7.76]
  - - [2.41, 7.76]
    - [3.27, 7.76]
  - - [3.27, 7.77]
    - [4.55, 7.77]
  - - [5.66, 7.77]
    - [6.01, 7.77]
  - - [0.0, 10.4]
    - [13.8, 10.4]
  - - [0.0, 0.0]
    - [0.0, 10.4]
  - - [3.27, 3.49]
    - [3.27, 4.2]
  - - [3.27, 5.37]
    - [3.27, 10.4]
  - - [3.37, 0.0]
    - [3.37, 3.49]
  - - [6.01, 0.0]
    - [6.01, 1.8]
  - - [6.01, 2.89]
    - [6.01, 4.57]
  - - [6.01, 5.65]
    - [6.01, 8.93]
  - - [6.01, 10.0]
    - [6.01, 10.4]
  - - [8.92, 0.0]
    - [8.92, 0.33]
  - - [8.92, 2.71]
    - [8.92, 5.17]
  - - [8.92, 6.45]
    - [8.92, 7.73]
  - - [9.38, 7.73]
    - [9.38, 8.91]
  - - [9.38, 9.92]
    - [9.38, 10.4]
  - - [13.8, 0.0]
    - [13.8, 10.4]
  obstacles:
  - shape: box
    center: [12.68, 10.07]
    size: [0.81, 0.45, 1.76]
    yaw_deg: 0.7
    color: '#5a6270'
  - shape: box
    center: [11.14, 4.28]
    size: [0.51, 0.54, 0.94]
    yaw_deg: 68.3
    color: '#5a6270'
  - shape: box
    center: [10.31, 6.38]
    size: [0.82, 0.7, 0.75]
    yaw_deg: 37.3
    color: '#a67b5b'
  - shape: box
    center: [13.13, 1.45]
    size: [0.51, 0.48, 0.98]
    yaw_deg: 11.4
    color: '#7b4a2a'
  - shape: box
    center: [10.45, 0.29]
    size: [0.94, 0.37, 1.83]
    yaw_deg: 1.7
    color: '#5a6270'
  - shape: cylinder
    center: [7.13, 1.11]
    radius: 0.24
    height: 1.16
    color: '#a67b5b'
  - shape: box
    center: [2.18, 9.38]
    size: [1.49, 0.65, 0.77]
    yaw_deg: 136.8
    color: '#5a6270'
  - shape: box
    center: [0.56, 5.4]
    size: [0.55, 0.48, 0.91]
    yaw_deg: 75.0
    color: '#3d5a40'
  - shape: cylinder
    center: [1.82, 5.07]
    radius: 0.22
    height: 0.67
    color: '#5c3b24'
episodes:
- id: train-008/000
  start: [4.48, 2.33]
  start_heading_deg: 15.3
  goal: [1.43, 1.73]
- id: train-008/001
  start: [0.38, 1.53]
  start_heading_deg: 63.7
  goal: [7.03, 0.62]
- id: train-008/002
  start: [8.22, 6.23]
  start_heading_deg: 70.2
  goal: [11.68, 8.38]
- id: train-008/003
  start: [5.33, 7.68]
  start_heading_deg: 112.2
  goal: [8.33, 1.62]
- id: train-008/004
  start: [4.12, 8.97]
  start_heading_deg: -73.9
  goal: [2.73, 4.83]
- id: train-008/005
  start: [11.93, 8.28]
  start_heading_deg: 111.6
  goal: [9.78, 4.98]
- id: train-008/006
  start: [8.68, 5.73]
  start_heading_deg: 178.3
  goal: [8.33, 1.33]
- id: train-008/007
  start: [11.68, 9.08]
  start_heading_deg: -79.6
  goal: [3.98, 5.08]
- id: train-008/008
  start: [1.68, 2.43]
  start_heading_deg: 26.3
  goal: [10.08, 2.27]
- id: train-008/009
  start: [4.93, 7.23]
  start_heading_deg: 100.4
  goal: [8.28, 1.18]
- id: train-008/010
  start: [10.08, 7.33]
  start_heading_deg: -36.5
  goal: [11.03, 9.58]
- id: train-008/011
  start: [10.88, 9.58]
  start_heading_deg: -44.8
  goal: [12.43, 1.58]
- id: train-008/012
  start: [10.83, 2.58]
  start_heading_deg: 44.1
  goal: [2.33, 6.58]
- id: train-008/013
  start: [11.68, 5.73]
  start_heading_deg: -52.4
  goal: [11.73, 8.12]
- id: train-008/014
  start: [8.43, 6.62]
  start_heading_deg: -118.2
  goal: [4.53, 8.47]
- id: train-008/015
  start: [12.73, 2.68]
  start_heading_deg: -97.2
  goal: [11.88, 3.83]
- id: train-008/016
  start: [2.43, 6.78]
  start_heading_deg: -62.3
  goal: [6.18, 9.62]
- id: train-008/017
  start: [2.02, 3.33]
  start_heading_deg: -70.8
  goal: [9.73, 1.93]
- id: train-008/018
  start: [10.58, 3.08]
  start_heading_deg: -79.6
  goal: [2.73, 1.12]
- id: train-008/019
  start: [11.58, 7.12]
  start_heading_deg: 109.4
  goal: [11.78, 8.53]
- id: train-008/020
  start: [10.03, 4.33]
  start_heading_deg: -29.6
  goal: [1.03, 2.88]
- id: train-008/021
  start: [11.73, 2.08]
  start_heading_deg: -177.4
  goal: [4.93, 4.48]
- id: train-008/022
  start: [1.07, 6.18]
  start_heading_deg: 150.6
  goal: [4.33, 6.08]
- id: train-008/023
  start: [1.43, 2.18]
  start_heading_deg: -93.9
  goal: [9.38, 3.62]
- id: train-008/024
  start: [7.83, 4.53]
  start_heading_deg: 123.0
  goal: [10.08, 1.98]
