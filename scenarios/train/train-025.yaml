# generated: askhelp scenarios generate --style train --seed 101 (scene 25)
format: askhelp-scenario/1
name: train-025
split: train
scene:
  size: [10.9, 8.8]
  wall_height: 2.5
  wall_thickness: 0.15
  floor_color: '#8a8a86'
  wall_color: '#efe4cf'
  ceiling_color: '#f7f7f7'
  floor_texture: {kind: planks, color2: '#71716d', scale: 1.0}
  wall_texture: {kind: stripes, color2: '#c3baa9', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [10.9, 0.0]
  - - [2.87, 2.8]
    - [6.11, 2.8]
  - - [0.0, 3.29]
    - [1.0, 3.29]
  - - [2.14, 3.29]
    - [2.87, 3.29]
  - - [7.66, 3.71]
    - [8.06, 3.71]
  - - [10.56, 3.71]
    - [10.9, 3.71]
  - - [7.66, 5.06]
    - [8.94, 5.06]
  - - [9.97, 5.06]
    - [10.9, 5.06]
  - - [0.0, 5.96]
    - [6.11, 5.96]
  - - [0.0, 8.8]
    - [10.9, 8.8]
  - - [0.0, 0.0]
    - [0.0, 8.8]
  - - [2.87, 0.0]
    - [2.87, 0.62]
  - - [2.87, 1.86]
    - [2.87, 3.86]
  - - [2.87, 5.0]
    - [2.87, 5.96]
  - - [3.09, 5.96]
    - [3.09, 7.34]
  - - [3.09, 8.35]
    - [3.09, 8.8]
  - - [6.11, 0.0]
    - [6.11, 1.3]
  - - [6.11, 2.43]
    - [6.11, 3.52]
  - - [6.11, 4.6]
    - [6.11, 6.75]
  - - [6.11, 8.04]
    - [6.11, 8.8]
  - - [7.66, 0.0]
    - [7.66, 1.29]
  - - [7.66, 2.42]
    - [7.66, 6.72]
  - - [7.66, 7.76]
    - [7.66, 8.8]
  - - [10.9, 0.0]
    - [10.9, 8.8]
  obstacles:
  - shape: box
    center: [4.74, 7.75]
    size: [0.53, 0.48, 0.99]
    yaw_deg: 69.5
    color: '#3d5a40'
  - shape: box
    center: [4.88, 4.89]
    size: [1.05, 0.85, 0.77]
    yaw_deg: 33.2
    color: '#3f2f25'
  - shape: box
    center: [4.83, 0.87]
    size: [0.48, 0.49, 0.98]
    yaw_deg: 98.7
    color: '#5c3b24'
episodes:
- id: train-025/000
  start: [8.18, 2.48]
  start_heading_deg: 67.0
  goal: [3.73, 7.83]
- id: train-025/001
  start: [0.33, 4.48]
  start_heading_deg: -93.5
  goal: [9.28, 7.18]
- id: train-025/002
  start: [2.18, 7.73]
  start_heading_deg: -4.2
  goal: [9.83, 1.53]
- id: train-025/003
  start: [3.43, 4.98]
  start_heading_deg: -92.8
  goal: [10.58, 4.53]
- id: train-025/004
  start: [9.18, 8.28]
  start_heading_deg: 88.9
  goal: [1.78, 3.08]
- id: train-025/005
  start: [7.12, 8.03]
  start_heading_deg: -83.5
  goal: [0.68, 1.83]
- id: train-025/006
  start: [0.38, 2.23]
  start_heading_deg: 141.5
  goal: [9.58, 7.93]
- id: train-025/007
  start: [4.03, 3.23]
  start_heading_deg: -41.8
  goal: [8.88, 3.78]
- id: train-025/008
  start: [2.33, 4.67]
  start_heading_deg: -168.1
  goal: [9.12, 7.93]
- id: train-025/009
  start: [6.43, 1.53]
  start_heading_deg: 50.5
  goal: [5.12, 3.38]
- id: train-025/010
  start: [9.08, 5.73]
  start_heading_deg: -30.3
  goal: [6.98, 2.18]
- id: train-025/011
  start: [3.62, 6.38]
  start_heading_deg: 114.4
  goal: [2.23, 6.62]
- id: train-025/012
  start: [3.62, 8.08]
  start_heading_deg: 127.1
  goal: [1.07, 4.78]
- id: train-025/013
  start: [1.68, 7.62]
  start_heading_deg: -99.2
  goal: [7.03, 3.58]
- id: train-025/014
  start: [8.83, 8.18]
  start_heading_deg: 71.6
  goal: [2.08, 3.88]
- id: train-025/015
  start: [3.73, 2.33]
  start_heading_deg: -175.8
  goal: [6.48, 0.53]
- id: train-025/016
  start: [8.58, 4.17]
  start_heading_deg: 55.9
  goal: [4.33, 6.33]
- id: train-025/017
  start: [4.28, 6.48]
  start_heading_deg: -21.4
  goal: [10.12, 0.53]
- id: train-025/018
  start: [2.53, 2.27]
  start_heading_deg: -106.5
  goal: [9.28, 6.23]
- id: train-025/019
  start: [7.33, 8.38]
  start_heading_deg: 5.4
  goal: [2.53, 1.83]
- id: train-025/020
  start: [1.58, 2.18]
  start_heading_deg: -101.1
  goal: [6.43, 7.18]
- id: train-025/021
  start: [7.28, 5.98]
  start_heading_deg: 158.4
  goal: [10.12, 2.38]
- id: train-025/022
  start: [3.38, 5.58]
  start_heading_deg: 176.9
  goal: [3.58, 2.43]
- id: train-025/023
  start: [3.53, 2.48]
  start_heading_deg: 148.2
  goal: [2.33, 1.48]
- id: train-025/024
  start: [8.78, 7.98]
  start_heading_deg: 44.7
  goal: [2.27, 4.73]
