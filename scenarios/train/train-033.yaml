# generated: askhelp scenarios generate --style train --seed 101 (scene 33)
format: askhelp-scenario/1
name: train-033
split: train
scene:
  size: [10.4, 8.4]
  wall_height: 2.5
  wall_thickness: 0.15
  floor_color: '#5d6166'
  wall_color: '#efe4cf'
  ceiling_color: '#f7f7f7'
  floor_texture: {kind: noise, color2: '#6d7278', scale: 1.0}
  walls:
  - - [0.0, 0.0]
    - [10.4, 0.0]
  - - [2.76, 3.34]
    - [3.29, 3.34]
  - - [4.31, 3.34]
    - [5.61, 3.34]
  - - [0.0, 4.23]
    - [0.31, 4.23]
  - - [1.48, 4.23]
    - [2.76, 4.23]
  - - [5.61, 4.45]
    - [10.4, 4.45]
  - - [2.76, 4.93]
    - [3.8, 4.93]
  - - [4.99, 4.93]
    - [5.61, 4.93]
  - - [0.0, 8.4]
    - [10.4, 8.4]
  - - [0.0, 0.0]
    - [0.0, 8.4]
  - - [2.76, 0.0]
    - [2.76, 5.87]
  - - [2.76, 6.99]
    - [2.76, 8.4]
  - - [5.61, 0.0]
    - [5.61, 0.39]
  - - [5.61, 1.51]
    - [5.61, 6.66]
  - - [5.61, 7.95]
    - [5.61, 8.4]
  - - [10.4, 0.0]
    - [10.4, 8.4]
  obstacles:
  - shape: box
    center: [9.86, 6.27]
    size: [2.18, 0.87, 0.76]
    yaw_deg: 88.1
    color: '#6b4f3a'
  - shape: box
    center: [8.23, 8.12]
    size: [1.13, 0.35, 1.32]
    yaw_deg: 0.8
    color: '#4a3526'
  - shape: cylinder
    center: [4.55, 6.23]
    radius: 0.22
    height: 0.86
    color: '#8c6d4f'
  - shape: box
    center: [3.95, 7.43]
    size: [1.31, 0.64, 0.76]
    yaw_deg: 35.5
    color: '#5c3b24'
  - shape: box
    center: [1.35, 6.35]
    size: [1.23, 0.85, 0.76]
    yaw_deg: 67.3
    color: '#5a6270'
  - shape: box
    center: [0.71, 8.12]
    size: [1.18, 0.35, 1.48]
    yaw_deg: -2.2
    color: '#5c3b24'
  - shape: box
    center: [1.96, 2.08]
    size: [1.99, 1.39, 0.51]
    yaw_deg: 88.4
    color: '#3f2f25'
  - shape: box
    center: [1.01, 0.26]
    size: [1.69, 0.31, 1.63]
    yaw_deg: -1.4
    color: '#8f3b2e'
episodes:
- id: train-033/000
  start: [3.33, 1.93]
  start_heading_deg: -178.7
  goal: [0.53, 6.73]
- id: train-033/001
  start: [1.88, 0.62]
  start_heading_deg: 80.6
  goal: [5.08, 7.68]
- id: train-033/002
  start: [2.83, 6.53]
  start_heading_deg: 19.8
  goal: [6.18, 1.58]
- id: train-033/003
  start: [0.62, 1.48]
  start_heading_deg: -34.5
  goal: [8.28, 4.83]
- id: train-033/004
  start: [3.83, 5.68]
  start_heading_deg: 63.0
  goal: [8.68, 1.93]
- id: train-033/005
  start: [7.88, 6.33]
  start_heading_deg: -44.0
  goal: [5.23, 6.48]
- id: train-033/006
  start: [3.58, 5.98]
  start_heading_deg: 119.2
  goal: [9.43, 3.73]
- id: train-033/007
  start: [2.12, 0.43]
  start_heading_deg: -94.6
  goal: [7.12, 7.68]
- id: train-033/008
  start: [8.38, 7.38]
  start_heading_deg: 18.4
  goal: [6.43, 1.62]
- id: train-033/009
  start: [4.62, 5.58]
  start_heading_deg: 67.9
  goal: [6.18, 1.93]
- id: train-033/010
  start: [7.48, 7.23]
  start_heading_deg: 105.1
  goal: [5.28, 2.43]
- id: train-033/011
  start: [6.33, 6.08]
  start_heading_deg: -121.4
  goal: [7.73, 3.73]
- id: train-033/012
  start: [8.58, 4.88]
  start_heading_deg: -166.7
  goal: [2.33, 7.23]
- id: train-033/013
  start: [6.78, 3.73]
  start_heading_deg: -33.1
  goal: [3.93, 4.58]
- id: train-033/014
  start: [7.08, 5.62]
  start_heading_deg: -68.8
  goal: [7.23, 1.23]
- id: train-033/015
  start: [4.38, 1.53]
  start_heading_deg: -18.0
  goal: [9.12, 4.83]
- id: train-033/016
  start: [3.73, 2.93]
  start_heading_deg: -165.7
  goal: [9.88, 7.62]
- id: train-033/017
  start: [4.98, 2.98]
  start_heading_deg: 116.7
  goal: [8.03, 2.88]
- id: train-033/018
  start: [0.88, 7.18]
  start_heading_deg: 34.1
  goal: [1.78, 3.93]
- id: train-033/019
  start: [3.18, 5.78]
  start_heading_deg: 136.5
  goal: [9.38, 1.28]
- id: train-033/020
  start: [9.28, 3.33]
  start_heading_deg: 109.4
  goal: [3.12, 2.83]
- id: train-033/021
  start: [3.73, 3.98]
  start_heading_deg: -10.2
  goal: [9.08, 4.93]
- id: train-033/022
  start: [3.58, 5.78]
  start_heading_deg: -66.3
  goal: [9.58, 0.38]
- id: train-033/023
  start: [7.93, 6.33]
  start_heading_deg: -70.7
  goal: [0.38, 3.78]
- id: train-033/024
  start: [1.88, 4.98]
  start_heading_deg: -5.5
  goal: [2.38, 3.62]
