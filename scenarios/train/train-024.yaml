# generated: askhelp scenarios generate --style train --seed 101 (scene 24)
format: askhelp-scenario/1
name: train-024
split: train
scene:
  size: [12.0, 7.7]
  wall_height: 2.5
  wall_thickness: 0.15
  floor_color: '#6e4b33'
  wall_color: '#d8c0c0'
  ceiling_color: '#f7f7f7'
  floor_texture: {kind: planks, color2: '#81583c', scale: 1.0}
  walls:
  - - [0.0, 0.0]
    - [12.0, 0.0]
  - - [0.0, 3.5]
    - [0.61, 3.5]
  - - [2.41, 3.5]
    - [3.52, 3.5]
  - - [4.61, 3.5]
    - [5.66, 3.5]
  - - [5.66, 4.87]
    - [6.07, 4.87]
  - - [7.27, 4.87]
    - [9.87, 4.87]
  - - [11.0, 4.87]
    - [12.0, 4.87]
  - - [0.0, 5.02]
    - [0.36, 5.02]
  - - [1.59, 5.02]
    - [4.08, 5.02]
  - - [5.3, 5.02]
    - [5.66, 5.02]
  - - [0.0, 7.7]
    - [12.0, 7.7]
  - - [0.0, 0.0]
    - [0.0, 7.7]
  - - [2.88, 0.0]
    - [2.88, 3.5]
  - - [2.91, 5.02]
    - [2.91, 6.24]
  - - [2.91, 7.36]
    - [2.91, 7.7]
  - - [5.66, 0.0]
    - [5.66, 1.63]
  - - [5.66, 2.66]
    - [5.66, 7.7]
  - - [8.59, 0.0]
    - [8.59, 6.07]
  - - [8.59, 7.23]
    - [8.59, 7.7]
  - - [12.0, 0.0]
    - [12.0, 7.7]
  obstacles:
  - shape: box
    center: [11.69, 6.12]
    size: [1.56, 0.41, 1.34]
    yaw_deg: 91.5
    color: '#6b4f3a'
  - shape: cylinder
    center: [9.78, 7.36]
    radius: 0.17
    height: 0.67
    color: '#8c6d4f'
  - shape: cylinder
    center: [9.73, 5.79]
    radius: 0.22
    height: 0.79
    color: '#3d5a40'
  - shape: box
    center: [9.81, 1.86]
    size: [0.5, 0.46, 0.94]
    yaw_deg: 57.2
    color: '#6b4f3a'
  - shape: cylinder
    center: [9.29, 0.72]
    radius: 0.29
    height: 1.02
    color: '#5c3b24'
  - shape: box
    center: [8.88, 3.76]
    size: [1.1, 0.38, 1.86]
    yaw_deg: 92.7
    color: '#5a6270'
  - shape: box
    center: [11.3, 2.49]
    size: [1.94, 1.19, 0.53]
    yaw_deg: 91.0
    color: '#3d5a40'
  - shape: box
    center: [6.4, 6.09]
    size: [0.46, 0.48, 0.97]
    yaw_deg: 147.1
    color: '#8c6d4f'
  - shape: cylinder
    center: [7.84, 5.28]
    radius: 0.28
    height: 0.96
    color: '#3d5a40'
  - shape: box
    center: [0.28, 6.55]
    size: [1.65, 0.36, 1.58]
    yaw_deg: 89.6
    color: '#6b4f3a'
  - shape: cylinder
    center: [4.45, 2.32]
    radius: 0.19
    height: 1.16
    color: '#3d5a40'
  - shape: cylinder
    center: [3.28, 0.7]
    radius: 0.25
    height: 1.07
    color: '#5a6270'
  - shape: box
    center: [0.52, 2.01]
    size: [0.55, 0.48, 0.97]
    yaw_deg: 129.7
    color: '#5c3b24'
  - shape: cylinder
    center: [0.44, 0.82]
    radius: 0.24
    height: 0.74
    color: '#8f3b2e'
episodes:
- id: train-024/000
  start: [1.28, 1.58]
  start_heading_deg: 75.4
  goal: [6.23, 0.98]
- id: train-024/001
  start: [4.88, 1.88]
  start_heading_deg: -118.5
  goal: [9.43, 2.23]
- id: train-024/002
  start: [7.98, 1.73]
  start_heading_deg: -130.0
  goal: [4.73, 0.93]
- id: train-024/003
  start: [2.58, 6.48]
  start_heading_deg: -89.3
  goal: [2.53, 0.53]
- id: train-024/004
  start: [7.93, 0.62]
  start_heading_deg: -118.6
  goal: [1.73, 6.53]
- id: train-024/005
  start: [1.12, 3.28]
  start_heading_deg: -24.2
  goal: [6.73, 4.62]
- id: train-024/006
  start: [10.33, 3.18]
  start_heading_deg: 128.8
  goal: [6.78, 6.58]
- id: train-024/007
  start: [6.73, 2.08]
  start_heading_deg: -108.9
  goal: [11.28, 0.83]
- id: train-024/008
  start: [11.12, 1.23]
  start_heading_deg: -51.4
  goal: [7.23, 5.58]
- id: train-024/009
  start: [7.68, 3.78]
  start_heading_deg: -37.2
  goal: [10.23, 2.93]
- id: train-024/010
  start: [3.83, 3.98]
  start_heading_deg: -132.1
  goal: [10.98, 4.42]
- id: train-024/011
  start: [4.23, 1.23]
  start_heading_deg: -85.3
  goal: [4.17, 4.17]
- id: train-024/012
  start: [8.12, 5.83]
  start_heading_deg: 32.9
  goal: [5.23, 5.83]
- id: train-024/013
  start: [6.48, 3.12]
  start_heading_deg: 101.8
  goal: [2.62, 6.62]
- id: train-024/014
  start: [4.98, 4.33]
  start_heading_deg: -131.4
  goal: [4.98, 2.68]
- id: train-024/015
  start: [5.12, 4.03]
  start_heading_deg: -94.7
  goal: [8.62, 6.58]
- id: train-024/016
  start: [10.38, 4.08]
  start_heading_deg: 153.9
  goal: [9.18, 5.48]
- id: train-024/017
  start: [4.67, 3.08]
  start_heading_deg: 118.5
  goal: [1.58, 2.78]
- id: train-024/018
  start: [7.88, 3.62]
  start_heading_deg: -141.7
  goal: [2.43, 7.28]
- id: train-024/019
  start: [10.08, 2.78]
  start_heading_deg: 173.8
  goal: [7.12, 6.53]
- id: train-024/020
  start: [3.28, 5.43]
  start_heading_deg: -10.6
  goal: [2.27, 6.62]
- id: train-024/021
  start: [7.33, 6.93]
  start_heading_deg: -144.2
  goal: [9.68, 3.93]
- id: train-024/022
  start: [1.53, 6.28]
  start_heading_deg: 10.3
  goal: [6.53, 5.28]
- id: train-024/023
  start: [3.83, 4.38]
  start_heading_deg: -159.2
  goal: [7.28, 3.12]
- id: train-024/024
  start: [10.08, 4.53]
  start_heading_deg: 104.7
  goal: [11.18, 6.73]
