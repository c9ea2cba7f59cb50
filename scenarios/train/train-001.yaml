# generated: askhelp scenarios generate --style train --seed 101 (scene 1)
format: askhelp-scenario/1
name: train-001
split: train
scene:
  size: [13.6, 7.1]
  wall_height: 2.5
  wall_thickness: 0.15
  floor_color: '#5d6166'
  wall_color: '#e4e4e0'
  ceiling_color: '#ece6da'
  floor_texture: {kind: planks, color2: '#6d7278', scale: 1.0}
  wall_texture: {kind: stripes, color2: '#babab7', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [13.6, 0.0]
  - - [4.37, 2.68]
    - [5.5, 2.68]
  - - [6.67, 2.68]
    - [7.86, 2.68]
  - - [10.12, 2.68]
    - [10.42, 2.68]
  - - [0.0, 3.21]
    - [0.41, 3.21]
  - - [1.53, 3.21]
    - [2.68, 3.21]
  - - [10.42, 4.33]
    - [11.07, 4.33]
  - - [12.29, 4.33]
    - [13.6, 4.33]
  - - [0.0, 7.1]
    - [13.6, 7.1]
  - - [0.0, 0.0]
    - [0.0, 7.1]
  - - [2.68, 0.0]
    - [2.68, 1.05]
  - - [2.68, 2.21]
    - [2.68, 4.42]
  - - [2.68, 5.47]
    - [2.68, 7.1]
  - - [4.37, 0.0]
    - [4.37, 0.76]
  - - [4.37, 1.96]
    - [4.37, 4.27]
  - - [4.37, 5.39]
    - [4.37, 7.1]
  - - [7.54, 2.68]
    - [7.54, 7.1]
  - - [7.56, 0.0]
    - [7.56, 0.49]
  - - [7.56, 2.31]
    - [7.56, 2.68]
  - - [10.42, 0.0]
    - [10.42, 2.98]
  - - [10.42, 4.03]
    - [10.42, 7.1]
  - - [13.6, 0.0]
    - [13.6, 7.1]
  obstacles:
  - shape: box
    center: [12.71, 5.77]
    size: [0.52, 0.48, 0.99]
    yaw_deg: 128.4
    color: '#3d5a40'
episodes:
- id: train-001/000
  start: [11.18, 2.08]
  start_heading_deg: 104.8
  goal: [6.23, 2.02]
- id: train-001/001
  start: [10.73, 5.12]
  start_heading_deg: -59.9
  goal: [5.33, 4.83]
- id: train-001/002
  start: [8.62, 1.98]
  start_heading_deg: 74.8
  goal: [12.48, 1.78]
- id: train-001/003
  start: [9.08, 6.28]
  start_heading_deg: -49.6
  goal: [1.53, 2.73]
- id: train-001/004
  start: [6.38, 6.33]
  start_heading_deg: -134.6
  goal: [4.03, 1.98]
- id: train-001/005
  start: [12.83, 0.48]
  start_heading_deg: -178.6
  goal: [7.18, 1.07]
- id: train-001/006
  start: [3.83, 1.28]
  start_heading_deg: -158.2
  goal: [10.03, 6.78]
- id: train-001/007
  start: [11.73, 5.43]
  start_heading_deg: 157.4
  goal: [9.98, 4.33]
- id: train-001/008
  start: [1.58, 3.93]
  start_heading_deg: -34.6
  goal: [1.93, 1.78]
- id: train-001/009
  start: [7.98, 3.62]
  start_heading_deg: -85.3
  goal: [11.93, 0.83]
- id: train-001/010
  start: [9.47, 3.43]
  start_heading_deg: 47.4
  goal: [5.03, 5.48]
- id: train-001/011
  start: [8.83, 5.18]
  start_heading_deg: -13.3
  goal: [2.98, 1.28]
- id: train-001/012
  start: [1.68, 1.62]
  start_heading_deg: 99.0
  goal: [13.18, 3.68]
- id: train-001/013
  start: [9.33, 6.53]
  start_heading_deg: 42.9
  goal: [0.78, 0.68]
- id: train-001/014
  start: [12.98, 1.07]
  start_heading_deg: 65.6
  goal: [6.83, 2.02]
- id: train-001/015
  start: [11.53, 0.98]
  start_heading_deg: 106.1
  goal: [5.08, 5.68]
- id: train-001/016
  start: [8.43, 3.93]
  start_heading_deg: -164.8
  goal: [0.68, 5.78]
- id: train-001/017
  start: [8.62, 2.58]
  start_heading_deg: -21.3
  goal: [4.88, 5.48]
- id: train-001/018
  start: [0.73, 6.43]
  start_heading_deg: -107.1
  goal: [5.62, 1.98]
- id: train-001/019
  start: [10.88, 3.48]
  start_heading_deg: 102.5
  goal: [0.88, 3.83]
- id: train-001/020
  start: [5.88, 3.93]
  start_heading_deg: 50.2
  goal: [12.62, 3.08]
- id: train-001/021
  start: [9.33, 3.12]
  start_heading_deg: 74.7
  goal: [12.38, 1.28]
- id: train-001/022
  start: [8.83, 2.12]
  start_heading_deg: -141.8
  goal: [12.62, 2.33]
- id: train-001/023
  start: [4.98, 2.18]
  start_heading_deg: -157.8
  goal: [0.43, 4.58]
- id: train-001/024
  start: [7.23, 2.12]
  start_heading_deg: 139.6
  goal: [6.68, 4.03]
