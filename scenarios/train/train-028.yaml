# generated: askhelp scenarios generate --style train --seed 101 (scene 28)
format: askhelp-scenario/1
name: train-028
split: train
scene:
  size: [9.4, 9.7]
  wall_height: 2.5
  wall_thickness: 0.15
  floor_color: '#8b5a2b'
  wall_color: '#efe4cf'
  ceiling_color: '#f7f7f7'
  floor_texture: {kind: noise, color2: '#a46a32', scale: 1.0}
  wall_texture: {kind: stripes, color2: '#c3baa9', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [9.4, 0.0]
  - - [0.0, 3.24]
    - [0.36, 3.24]
  - - [1.45, 3.24]
    - [7.36, 3.24]
  - - [8.41, 3.24]
    - [9.4, 3.24]
  - - [0.0, 6.31]
    - [5.1, 6.31]
  - - [5.1, 6.91]
    - [7.26, 6.91]
  - - [8.51, 6.91]
    - [9.4, 6.91]
  - - [0.0, 9.7]
    - [9.4, 9.7]
  - - [0.0, 0.0]
    - [0.0, 9.7]
  - - [3.13, 0.0]
    - [3.13, 0.36]
  - - [3.13, 2.76]
    - [3.13, 3.24]
  - - [5.1, 3.24]
    - [5.1, 7.47]
  - - [5.1, 8.5]
    - [5.1, 9.7]
  - - [5.76, 0.0]
    - [5.76, 1.03]
  - - [5.76, 2.06]
    - [5.76, 3.24]
  - - [9.4, 0.0]
    - [9.4, 9.7]
  obstacles:
  - shape: box
    center: [6.31, 9.41]
    size: [1.23, 0.37, 1.85]
    yaw_deg: -0.1
    color: '#3d5a40'
  - shape: box
    center: [6.42, 8.37]
    size: [0.47, 0.53, 0.91]
    yaw_deg: 62.8
    color: '#8c6d4f'
  - shape: box
    center: [5.72, 4.78]
    size: [2.07, 1.03, 0.53]
    yaw_deg: 90.8
    color: '#6b4f3a'
  - shape: box
    center: [9.08, 3.94]
    size: [1.14, 0.42, 1.38]
    yaw_deg: 88.3
    color: '#6b4f3a'
  - shape: box
    center: [0.58, 7.51]
    size: [2.17, 0.95, 0.83]
    yaw_deg: 89.6
    color: '#4a3526'
  - shape: cylinder
    center: [3.73, 5.82]
    radius: 0.26
    height: 0.86
    color: '#6b4f3a'
  - shape: box
    center: [8.65, 1.35]
    size: [0.46, 0.55, 0.95]
    yaw_deg: 52.4
    color: '#3f2f25'
  - shape: box
    center: [1.85, 1.44]
    size: [1.14, 0.68, 0.76]
    yaw_deg: 81.9
    color: '#8f3b2e'
episodes:
- id: train-028/000
  start: [7.18, 7.62]
  start_heading_deg: -73.2
  goal: [1.43, 8.53]
- id: train-028/001
  start: [7.28, 6.43]
  start_heading_deg: -153.7
  goal: [3.58, 0.33]
- id: train-028/002
  start: [2.88, 7.38]
  start_heading_deg: -44.8
  goal: [6.98, 4.78]
- id: train-028/003
  start: [7.48, 2.83]
  start_heading_deg: -174.2
  goal: [1.62, 8.97]
- id: train-028/004
  start: [3.03, 8.08]
  start_heading_deg: 126.2
  goal: [6.12, 0.53]
- id: train-028/005
  start: [0.58, 2.58]
  start_heading_deg: -104.8
  goal: [7.98, 5.48]
- id: train-028/006
  start: [7.48, 3.73]
  start_heading_deg: 83.7
  goal: [1.33, 7.83]
- id: train-028/007
  start: [4.48, 8.62]
  start_heading_deg: 66.1
  goal: [8.33, 2.08]
- id: train-028/008
  start: [7.23, 5.53]
  start_heading_deg: -128.0
  goal: [1.93, 9.12]
- id: train-028/009
  start: [8.88, 4.78]
  start_heading_deg: 5.5
  goal: [3.28, 2.33]
- id: train-028/010
  start: [4.73, 8.58]
  start_heading_deg: -126.0
  goal: [6.53, 4.53]
- id: train-028/011
  start: [8.12, 9.33]
  start_heading_deg: -9.7
  goal: [3.98, 2.33]
- id: train-028/012
  start: [2.43, 0.88]
  start_heading_deg: -52.5
  goal: [3.23, 5.12]
- id: train-028/013
  start: [8.22, 1.83]
  start_heading_deg: 163.6
  goal: [4.78, 9.33]
- id: train-028/014
  start: [6.93, 0.62]
  start_heading_deg: 158.3
  goal: [5.08, 0.38]
- id: train-028/015
  start: [6.58, 1.78]
  start_heading_deg: 155.4
  goal: [5.73, 6.18]
- id: train-028/016
  start: [7.18, 2.68]
  start_heading_deg: 110.5
  goal: [1.62, 8.78]
- id: train-028/017
  start: [6.28, 1.18]
  start_heading_deg: 102.4
  goal: [3.88, 5.23]
- id: train-028/018
  start: [7.58, 7.93]
  start_heading_deg: -132.3
  goal: [3.28, 2.38]
- id: train-028/019
  start: [6.18, 2.02]
  start_heading_deg: -34.1
  goal: [5.83, 8.28]
- id: train-028/020
  start: [1.83, 2.68]
  start_heading_deg: -170.7
  goal: [3.12, 5.12]
- id: train-028/021
  start: [7.38, 6.08]
  start_heading_deg: -10.4
  goal: [5.93, 8.88]
- id: train-028/022
  start: [6.48, 0.43]
  start_heading_deg: 62.5
  goal: [6.68, 7.43]
- id: train-028/023
  start: [8.03, 3.03]
  start_heading_deg: -51.4
  goal: [1.62, 7.68]
- id: train-028/024
  start: [7.28, 8.03]
  start_heading_deg: 130.2
  goal: [5.08, 2.43]
