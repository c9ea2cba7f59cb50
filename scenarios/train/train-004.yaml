# generated: askhelp scenarios generate --style train --seed 101 (scene 4)
format: askhelp-scenario/1
name: train-004
split: train
scene:
  size: [10.4, 9.6]
  wall_height: 2.5
  wall_thickness: 0.15
  floor_color: '#8b5a2b'
  wall_color: '#efe4cf'
  ceiling_color: '#f7f7f7'
  floor_texture: {kind: noise, color2: '#a46a32', scale: 1.0}
  walls:
  - - [0.0, 0.0]
    - [10.4, 0.0]
  - - [0.0, 4.77]
    - [0.32, 4.77]
  - - [2.83, 4.77]
    - [4.71, 4.77]
  - - [5.71, 4.77]
    - [7.92, 4.77]
  - - [8.97, 4.77]
    - [10.4, 4.77]
  - - [0.0, 9.6]
    - [10.4, 9.6]
  - - [0.0, 0.0]
    - [0.0, 9.6]
  - - [3.76, 4.77]
    - [3.76, 6.02]
  - - [3.76, 7.16]
    - [3.76, 9.6]
  - - [4.12, 0.0]
    - [4.12, 0.89]
  - - [4.12, 2.0]
    - [4.12, 4.77]
  - - [6.76, 4.77]
    - [6.76, 9.6]
  - - [7.56, 0.0]
    - [7.56, 1.06]
  - - [7.56, 2.35]
    - [7.56, 4.77]
  - - [10.4, 0.0]
    - [10.4, 9.6]
  obstacles:
  - shape: box
    center: [9.67, 9.28]
    size: [1.07, 0.42, 1.94]
    yaw_deg: 1.3
    color: '#8f3b2e'
  - shape: box
    center: [5.31, 6.91]
    size: [1.12, 0.89, 0.76]
    yaw_deg: 8.0
    color: '#6b4f3a'
  - shape: box
    center: [5.23, 9.04]
    size: [1.96, 0.9, 0.85]
    yaw_deg: 1.8
    color: '#5a6270'
  - shape: box
    center: [2.23, 6.48]
    size: [1.28, 0.76, 0.75]
    yaw_deg: 56.3
    color: '#5a6270'
  - shape: box
    center: [1.7, 9.09]
    size: [1.83, 0.8, 0.88]
    yaw_deg: -1.5
    color: '#8c6d4f'
  - shape: box
    center: [5.8, 2.82]
    size: [1.2, 0.66, 0.78]
    yaw_deg: 102.9
    color: '#3f2f25'
  - shape: cylinder
    center: [4.67, 3.86]
    radius: 0.2
    height: 0.61
    color: '#3f2f25'
episodes:
- id: train-004/000
  start: [8.03, 4.28]
  start_heading_deg: -143.9
  goal: [1.62, 5.62]
- id: train-004/001
  start: [7.93, 2.68]
  start_heading_deg: 169.8
  goal: [1.62, 7.58]
- id: train-004/002
  start: [8.88, 5.23]
  start_heading_deg: 117.0
  goal: [1.68, 4.53]
- id: train-004/003
  start: [6.68, 2.83]
  start_heading_deg: -21.0
  goal: [6.28, 6.53]
- id: train-004/004
  start: [8.53, 2.73]
  start_heading_deg: 65.8
  goal: [3.93, 6.53]
- id: train-004/005
  start: [8.43, 5.58]
  start_heading_deg: 13.1
  goal: [1.93, 4.93]
- id: train-004/006
  start: [3.23, 5.73]
  start_heading_deg: 49.9
  goal: [5.62, 1.07]
- id: train-004/007
  start: [4.12, 5.93]
  start_heading_deg: -20.7
  goal: [3.93, 1.28]
- id: train-004/008
  start: [6.23, 4.08]
  start_heading_deg: -29.6
  goal: [1.38, 1.68]
- id: train-004/009
  start: [1.78, 3.48]
  start_heading_deg: -67.6
  goal: [5.48, 4.42]
- id: train-004/010
  start: [4.88, 4.28]
  start_heading_deg: -93.5
  goal: [1.43, 0.48]
- id: train-004/011
  start: [6.18, 8.12]
  start_heading_deg: 39.1
  goal: [2.98, 8.18]
- id: train-004/012
  start: [4.08, 7.53]
  start_heading_deg: 164.8
  goal: [8.08, 5.98]
- id: train-004/013
  start: [2.33, 4.62]
  start_heading_deg: 154.8
  goal: [7.78, 1.33]
- id: train-004/014
  start: [2.38, 5.28]
  start_heading_deg: -71.4
  goal: [9.38, 1.28]
- id: train-004/015
  start: [8.88, 5.18]
  start_heading_deg: -34.7
  goal: [2.27, 5.28]
- id: train-004/016
  start: [3.03, 0.78]
  start_heading_deg: 142.5
  goal: [7.53, 8.97]
- id: train-004/017
  start: [8.68, 2.78]
  start_heading_deg: 175.0
  goal: [7.03, 3.08]
- id: train-004/018
  start: [3.73, 3.53]
  start_heading_deg: -72.5
  goal: [7.23, 3.33]
- id: train-004/019
  start: [1.93, 4.67]
  start_heading_deg: -114.2
  goal: [8.38, 1.28]
- id: train-004/020
  start: [1.73, 5.43]
  start_heading_deg: 152.2
  goal: [8.72, 1.62]
- id: train-004/021
  start: [8.18, 4.28]
  start_heading_deg: 129.0
  goal: [5.58, 7.68]
- id: train-004/022
  start: [8.08, 1.53]
  start_heading_deg: -129.0
  goal: [1.88, 5.38]
- id: train-004/023
  start: [6.12, 6.93]
  start_heading_deg: -150.1
  goal: [1.62, 4.58]
- id: train-004/024
  start: [9.33, 5.73]
  start_heading_deg: -73.2
  goal: [6.78, 2.53]
