# generated: askhelp scenarios generate --style train --seed 101 (scene 12)
format: askhelp-scenario/1
name: train-012
split: train
scene:
  size: [12.5, 9.3]
  wall_height: 2.5
  wall_thickness: 0.15
  floor_color: '#8b5a2b'
  wall_color: '#b9c2c8'
  ceiling_color: '#f7f7f7'
  floor_texture: {kind: noise, color2: '#a46a32', scale: 1.0}
  wall_texture: {kind: stripes, color2: '#979fa4', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [12.5, 0.0]
  - - [4.64, 2.62]
    - [9.55, 2.62]
  - - [0.0, 2.77]
    - [0.59, 2.77]
  - - [1.77, 2.77]
    - [3.18, 2.77]
  - - [9.55, 2.8]
    - [10.39, 2.8]
  - - [11.49, 2.8]
    - [12.5, 2.8]
  - - [0.0, 4.4]
    - [1.73, 4.4]
  - - [2.79, 4.4]
    - [3.18, 4.4]
  - - [4.64, 5.72]
    - [5.18, 5.72]
  - - [6.37, 5.72]
    - [7.82, 5.72]
  - - [8.85, 5.72]
    - [12.5, 5.72]
  - - [0.0, 9.3]
    - [12.5, 9.3]
  - - [0.0, 0.0]
    - [0.0, 9.3]
  - - [3.18, 0.0]
    - [3.18, 1.21]
  - - [3.18, 2.3]
    - [3.18, 3.07]
  - - [3.18, 4.1]
    - [3.18, 7.68]
  - - [3.18, 8.97]
    - [3.18, 9.3]
  - - [4.64, 0.0]
    - [4.64, 0.58]
  - - [4.64, 1.69]
    - [4.64, 4.03]
  - - [4.64, 5.3]
    - [4.64, 7.66]
  - - [4.64, 8.86]
    - [4.64, 9.3]
  - - [7.52, 5.72]
    - [7.52, 6.94]
  - - [7.52, 8.1]
    - [7.52, 9.3]
  - - [9.15, 5.72]
    - [9.15, 6.81]
  - - [9.15, 7.85]
    - [9.15, 9.3]
  - - [9.55, 0.0]
    - [9.55, 0.57]
  - - [9.55, 1.64]
    - [9.55, 3.63]
  - - [9.55, 4.85]
    - [9.55, 5.72]
  - - [12.5, 0.0]
    - [12.5, 9.3]
  obstacles:
  - shape: box
    center: [11.76, 8.34]
    size: [0.47, 0.53, 0.89]
    yaw_deg: 167.6
    color: '#5c3b24'
  - shape: cylinder
    center: [10.53, 7.17]
    radius: 0.27
    height: 1.0
    color: '#5c3b24'
  - shape: box
    center: [5.79, 7.2]
    size: [0.51, 0.54, 0.9]
    yaw_deg: 118.2
    color: '#3d5a40'
  - shape: box
    center: [6.83, 6.34]
    size: [0.52, 0.49, 0.89]
    yaw_deg: 0.5
    color: '#7b4a2a'
  - shape: cylinder
    center: [11.39, 4.95]
    radius: 0.26
    height: 0.69
    color: '#4a3526'
  - shape: cylinder
    center: [11.17, 1.39]
    radius: 0.25
    height: 1.06
    color: '#6b4f3a'
  - shape: box
    center: [0.78, 8.2]
    size: [1.9, 1.35, 0.65]
    yaw_deg: 87.6
    color: '#a67b5b'
  - shape: box
    center: [1.28, 1.42]
    size: [0.55, 0.51, 0.88]
    yaw_deg: 50.7
    color: '#8f3b2e'
episodes:
- id: train-012/000
  start: [1.07, 2.62]
  start_heading_deg: 41.7
  goal: [0.62, 6.12]
- id: train-012/001
  start: [10.23, 4.67]
  start_heading_deg: 80.8
  goal: [10.03, 8.18]
- id: train-012/002
  start: [11.12, 3.68]
  start_heading_deg: -68.2
  goal: [3.83, 1.23]
- id: train-012/003
  start: [0.98, 2.18]
  start_heading_deg: 136.2
  goal: [5.78, 3.62]
- id: train-012/004
  start: [5.08, 3.73]
  start_heading_deg: -96.5
  goal: [8.47, 2.23]
- id: train-012/005
  start: [10.48, 1.43]
  start_heading_deg: -163.2
  goal: [10.43, 8.83]
- id: train-012/006
  start: [6.73, 0.68]
  start_heading_deg: -123.5
  goal: [7.33, 7.83]
- id: train-012/007
  start: [7.98, 3.43]
  start_heading_deg: -24.4
  goal: [10.58, 6.12]
- id: train-012/008
  start: [10.78, 7.62]
  start_heading_deg: -42.3
  goal: [8.18, 6.62]
- id: train-012/009
  start: [7.43, 4.48]
  start_heading_deg: -2.1
  goal: [7.23, 7.93]
- id: train-012/010
  start: [1.78, 4.93]
  start_heading_deg: -111.8
  goal: [5.53, 8.72]
- id: train-012/011
  start: [6.83, 3.33]
  start_heading_deg: -101.8
  goal: [2.48, 5.62]
- id: train-012/012
  start: [0.68, 1.73]
  start_heading_deg: 70.5
  goal: [7.73, 3.78]
- id: train-012/013
  start: [6.12, 1.12]
  start_heading_deg: -102.7
  goal: [8.18, 6.03]
- id: train-012/014
  start: [10.73, 5.28]
  start_heading_deg: -46.7
  goal: [2.93, 1.53]
- id: train-012/015
  start: [5.62, 5.62]
  start_heading_deg: -131.9
  goal: [2.08, 4.33]
- id: train-012/016
  start: [10.33, 7.88]
  start_heading_deg: -122.6
  goal: [11.78, 3.38]
- id: train-012/017
  start: [9.98, 2.23]
  start_heading_deg: -15.1
  goal: [8.83, 2.23]
- id: train-012/018
  start: [7.78, 2.27]
  start_heading_deg: 50.4
  goal: [2.93, 8.18]
- id: train-012/019
  start: [3.78, 6.08]
  start_heading_deg: -16.6
  goal: [6.83, 7.08]
- id: train-012/020
  start: [12.18, 4.93]
  start_heading_deg: 45.2
  goal: [8.83, 1.43]
- id: train-012/021
  start: [8.97, 3.88]
  start_heading_deg: 172.0
  goal: [3.62, 0.43]
- id: train-012/022
  start: [7.12, 4.83]
  start_heading_deg: -131.1
  goal: [1.93, 7.88]
- id: train-012/023
  start: [11.53, 3.83]
  start_heading_deg: 106.1
  goal: [11.93, 2.33]
- id: train-012/024
  start: [3.83, 8.93]
  start_heading_deg: 10.6
  goal: [10.23, 2.48]
