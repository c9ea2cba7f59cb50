# generated: askhelp scenarios generate --style train --seed 101 (scene 3)
format: askhelp-scenario/1
name: train-003
split: train
scene:
  size: [13.1, 7.0]
  wall_height: 2.5
  wall_thickness: 0.15
  floor_color: '#7a4e2d'
  wall_color: '#cdbb9e'
  ceiling_color: '#f2efe8'
  floor_texture: {kind: noise, color2: '#8f5c35', scale: 1.0}
  walls:
  - - [0.0, 0.0]
    - [13.1, 0.0]
  - - [8.27, 2.83]
    - [11.27, 2.83]
  - - [12.53, 2.83]
    - [13.1, 2.83]
  - - [3.72, 2.9]
    - [6.75, 2.9]
  - - [7.87, 2.9]
    - [8.27, 2.9]
  - - [0.0, 4.15]
    - [2.12, 4.15]
  - - [3.31, 4.15]
    - [3.72, 4.15]
  - - [3.72, 4.24]
    - [6.24, 4.24]
  - - [7.34, 4.24]
    - [8.27, 4.24]
  - - [0.0, 7.0]
    - [13.1, 7.0]
  - - [0.0, 0.0]
    - [0.0, 7.0]
  - - [3.72, 0.0]
    - [3.72, 1.34]
  - - [3.72, 2.56]
    - [3.72, 5.04]
  - - [3.72, 6.23]
    - [3.72, 7.0]
  - - [8.27, 0.0]
    - [8.27, 0.32]
  - - [8.27, 2.48]
    - [8.27, 4.66]
  - - [8.27, 6.44]
    - [8.27, 7.0]
  - - [13.1, 0.0]
    - [13.1, 7.0]
  obstacles:
  - shape: box
    center: [11.84, 6.07]
    size: [1.29, 0.87, 0.73]
    yaw_deg: 169.5
    color: '#6b4f3a'
  - shape: cylinder
    center: [9.47, 3.41]
    radius: 0.22
    height: 0.91
    color: '#8f3b2e'
  - shape: box
    center: [12.81, 0.66]
    size: [0.97, 0.37, 1.7]
    yaw_deg: 91.6
    color: '#a67b5b'
  - shape: box
    center: [9.85, 1.9]
    size: [0.47, 0.53, 0.99]
    yaw_deg: 36.0
    color: '#3d5a40'
  - shape: box
    center: [6.74, 5.92]
    size: [0.51, 0.49, 0.95]
    yaw_deg: 176.7
    color: '#5a6270'
  - shape: box
    center: [5.12, 6.74]
    size: [1.32, 0.31, 1.87]
    yaw_deg: 1.9
    color: '#a67b5b'
  - shape: cylinder
    center: [0.44, 3.17]
    radius: 0.24
    height: 0.94
    color: '#6b4f3a'
episodes:
- id: train-003/000
  start: [5.48, 3.53]
  start_heading_deg: 165.8
  goal: [2.98, 6.03]
- id: train-003/001
  start: [9.93, 4.03]
  start_heading_deg: 86.0
  goal: [0.58, 3.68]
- id: train-003/002
  start: [4.03, 3.48]
  start_heading_deg: -64.1
  goal: [4.17, 5.62]
- id: train-003/003
  start: [0.73, 5.73]
  start_heading_deg: 7.9
  goal: [8.58, 2.43]
- id: train-003/004
  start: [1.28, 1.33]
  start_heading_deg: 20.2
  goal: [9.12, 5.68]
- id: train-003/005
  start: [10.12, 5.53]
  start_heading_deg: -33.7
  goal: [10.62, 1.28]
- id: train-003/006
  start: [10.78, 6.38]
  start_heading_deg: -68.1
  goal: [6.73, 0.98]
- id: train-003/007
  start: [6.23, 6.33]
  start_heading_deg: 133.6
  goal: [6.08, 2.02]
- id: train-003/008
  start: [3.18, 4.88]
  start_heading_deg: 74.0
  goal: [8.78, 3.18]
- id: train-003/009
  start: [6.18, 5.08]
  start_heading_deg: 118.5
  goal: [5.43, 1.83]
- id: train-003/010
  start: [10.48, 2.33]
  start_heading_deg: 89.6
  goal: [2.48, 5.33]
- id: train-003/011
  start: [2.18, 0.93]
  start_heading_deg: -7.2
  goal: [8.28, 5.98]
- id: train-003/012
  start: [10.62, 3.78]
  start_heading_deg: -178.9
  goal: [7.98, 0.62]
- id: train-003/013
  start: [0.48, 2.12]
  start_heading_deg: 7.7
  goal: [10.33, 4.67]
- id: train-003/014
  start: [5.23, 5.43]
  start_heading_deg: 128.0
  goal: [3.33, 2.78]
- id: train-003/015
  start: [0.53, 3.83]
  start_heading_deg: 72.4
  goal: [5.78, 4.58]
- id: train-003/016
  start: [3.03, 2.98]
  start_heading_deg: -83.3
  goal: [10.23, 4.88]
- id: train-003/017
  start: [9.47, 5.98]
  start_heading_deg: 153.8
  goal: [8.72, 0.93]
- id: train-003/018
  start: [6.43, 5.08]
  start_heading_deg: 2.9
  goal: [2.83, 1.07]
- id: train-003/019
  start: [5.93, 1.78]
  start_heading_deg: 175.6
  goal: [2.12, 5.58]
- id: train-003/020
  start: [8.68, 3.23]
  start_heading_deg: 104.1
  goal: [1.23, 5.33]
- id: train-003/021
  start: [1.68, 0.58]
  start_heading_deg: -52.6
  goal: [0.98, 6.08]
- id: train-003/022
  start: [3.28, 0.88]
  start_heading_deg: 76.1
  goal: [5.08, 5.98]
- id: train-003/023
  start: [6.38, 3.23]
  start_heading_deg: -27.9
  goal: [6.28, 0.88]
- id: train-003/024
  start: [7.58, 0.98]
  start_heading_deg: 43.0
  goal: [2.38, 5.98]
