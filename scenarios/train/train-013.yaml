# generated: askhelp scenarios generate --style train --seed 101 (scene 13)
format: askhelp-scenario/1
name: train-013
split: train
scene:
  size: [9.9, 10.0]
  wall_height: 2.5
  wall_thickness: 0.15
  floor_color: '#8a8a86'
  wall_color: '#c8c8c4'
  ceiling_color: '#ece6da'
  floor_texture: {kind: checker, color2: '#71716d', scale: 1.0}
  wall_texture: {kind: stripes, color2: '#a4a4a0', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [9.9, 0.0]
  - - [0.0, 4.22]
    - [0.79, 4.22]
  - - [1.95, 4.22]
    - [3.04, 4.22]
  - - [4.19, 4.22]
    - [9.9, 4.22]
  - - [6.25, 7.01]
    - [8.44, 7.01]
  - - [9.56, 7.01]
    - [9.9, 7.01]
  - - [0.0, 7.34]
    - [0.6, 7.34]
  - - [2.34, 7.34]
    - [6.25, 7.34]
  - - [0.0, 10.0]
    - [9.9, 10.0]
  - - [0.0, 0.0]
    - [0.0, 10.0]
  - - [2.66, 4.22]
    - [2.66, 7.34]
  - - [3.39, 7.34]
    - [3.39, 8.47]
  - - [3.39, 9.65]
    - [3.39, 10.0]
  - - [4.87, 0.0]
    - [4.87, 0.99]
  - - [4.87, 2.28]
    - [4.87, 4.22]
  - - [6.25, 4.22]
    - [6.25, 4.7]
  - - [6.25, 6.15]
    - [6.25, 8.07]
  - - [6.25, 9.3]
    - [6.25, 10.0]
  - - [6.49, 0.0]
    - [6.49, 1.59]
  - - [6.49, 2.73]
    - [6.49, 4.22]
  - - [9.9, 0.0]
    - [9.9, 10.0]
  obstacles:
  - shape: box
    center: [8.59, 8.51]
    size: [0.51, 0.5, 0.94]
    yaw_deg: 172.7
    color: '#8f3b2e'
  - shape: box
    center: [9.6, 8.46]
    size: [1.08, 0.4, 1.9]
    yaw_deg: 91.5
    color: '#8c6d4f'
  - shape: cylinder
    center: [9.37, 4.89]
    radius: 0.26
    height: 0.81
    color: '#3d5a40'
  - shape: box
    center: [4.72, 8.98]
    size: [0.51, 0.49, 0.94]
    yaw_deg: 87.9
    color: '#3f2f25'
  - shape: box
    center: [1.51, 8.71]
    size: [0.49, 0.54, 0.96]
    yaw_deg: 173.6
    color: '#3d5a40'
  - shape: box
    center: [3.23, 6.17]
    size: [1.77, 0.93, 0.89]
    yaw_deg: 88.2
    color: '#4a3526'
  - shape: box
    center: [4.95, 6.4]
    size: [1.0, 0.87, 0.74]
    yaw_deg: 7.7
    color: '#5a6270'
  - shape: box
    center: [0.26, 5.99]
    size: [1.04, 0.31, 1.57]
    yaw_deg: 91.0
    color: '#8c6d4f'
  - shape: cylinder
    center: [2.06, 6.07]
    radius: 0.2
    height: 0.95
    color: '#3d5a40'
  - shape: box
    center: [8.19, 3.65]
    size: [1.67, 0.93, 0.83]
    yaw_deg: 0.2
    color: '#6b4f3a'
  - shape: box
    center: [3.52, 0.27]
    size: [1.26, 0.32, 1.78]
    yaw_deg: -2.8
    color: '#3f2f25'
  - shape: box
    center: [0.56, 2.18]
    size: [1.68, 0.91, 0.8]
    yaw_deg: 87.9
    color: '#4a3526'
episodes:
- id: train-013/000
  start: [3.93, 2.02]
  start_heading_deg: -3.1
  goal: [2.43, 3.58]
- id: train-013/001
  start: [0.78, 5.62]
  start_heading_deg: 18.6
  goal: [5.23, 3.03]
- id: train-013/002
  start: [6.68, 8.43]
  start_heading_deg: 70.3
  goal: [0.73, 5.68]
- id: train-013/003
  start: [0.43, 4.88]
  start_heading_deg: -116.2
  goal: [9.08, 9.28]
- id: train-013/004
  start: [4.33, 1.73]
  start_heading_deg: 175.2
  goal: [8.88, 6.28]
- id: train-013/005
  start: [1.12, 3.53]
  start_heading_deg: 41.0
  goal: [6.12, 3.23]
- id: train-013/006
  start: [2.12, 1.43]
  start_heading_deg: 154.4
  goal: [7.73, 8.72]
- id: train-013/007
  start: [3.62, 3.78]
  start_heading_deg: -79.0
  goal: [7.03, 2.83]
- id: train-013/008
  start: [1.58, 4.33]
  start_heading_deg: 169.3
  goal: [5.23, 9.33]
- id: train-013/009
  start: [7.73, 6.12]
  start_heading_deg: -81.9
  goal: [3.48, 1.48]
- id: train-013/010
  start: [9.03, 5.43]
  start_heading_deg: -51.4
  goal: [3.33, 1.03]
- id: train-013/011
  start: [6.78, 1.98]
  start_heading_deg: -96.7
  goal: [9.47, 7.62]
- id: train-013/012
  start: [4.67, 4.58]
  start_heading_deg: 138.5
  goal: [6.62, 1.93]
- id: train-013/013
  start: [9.43, 3.73]
  start_heading_deg: 107.9
  goal: [3.53, 3.73]
- id: train-013/014
  start: [3.58, 3.68]
  start_heading_deg: -123.1
  goal: [6.38, 8.47]
- id: train-013/015
  start: [7.28, 5.83]
  start_heading_deg: 112.7
  goal: [5.73, 1.53]
- id: train-013/016
  start: [4.28, 2.58]
  start_heading_deg: -131.9
  goal: [2.98, 8.53]
- id: train-013/017
  start: [6.03, 3.53]
  start_heading_deg: -27.9
  goal: [9.33, 6.23]
- id: train-013/018
  start: [2.88, 7.93]
  start_heading_deg: 46.9
  goal: [9.58, 6.18]
- id: train-013/019
  start: [3.83, 7.88]
  start_heading_deg: 41.6
  goal: [4.42, 3.53]
- id: train-013/020
  start: [5.73, 9.38]
  start_heading_deg: 159.1
  goal: [2.98, 2.33]
- id: train-013/021
  start: [3.73, 3.73]
  start_heading_deg: -35.4
  goal: [1.12, 7.58]
- id: train-013/022
  start: [6.18, 5.53]
  start_heading_deg: 70.8
  goal: [1.62, 5.33]
- id: train-013/023
  start: [5.73, 6.33]
  start_heading_deg: -6.9
  goal: [0.68, 9.43]
- id: train-013/024
  start: [4.98, 4.88]
  start_heading_deg: 129.9
  goal: [4.38, 0.88]
