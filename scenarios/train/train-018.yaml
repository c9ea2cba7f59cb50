# generated: askhelp scenarios generate --style train --seed 101 (scene 18)
format: askhelp-scenario/1
name: train-018
split: train
scene:
  size: [10.7, 9.0]
  wall_height: 2.5
  wall_thickness: 0.15
  floor_color: '#8a8a86'
  wall_color: '#d9cbb0'
  ceiling_color: '#f2efe8'
  floor_texture: {kind: noise, color2: '#71716d', scale: 1.0}
  wall_texture: {kind: noise, color2: '#b1a690', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [10.7, 0.0]
  - - [0.0, 4.28]
    - [1.34, 4.28]
  - - [2.64, 4.28]
    - [7.69, 4.28]
  - - [7.69, 5.06]
    - [8.46, 5.06]
  - - [9.61, 5.06]
    - [10.7, 5.06]
  - - [7.69, 6.38]
    - [8.37, 6.38]
  - - [9.47, 6.38]
    - [10.7, 6.38]
  - - [0.0, 9.0]
    - [10.7, 9.0]
  - - [0.0, 0.0]
    - [0.0, 9.0]
  - - [3.01, 0.0]
    - [3.01, 0.54]
  - - [3.01, 1.62]
    - [3.01, 4.28]
  - - [3.28, 4.28]
    - [3.28, 7.05]
  - - [3.28, 8.07]
    - [3.28, 9.0]
  - - [4.37, 0.0]
    - [4.37, 1.43]
  - - [4.37, 2.68]
    - [4.37, 4.28]
  - - [7.69, 0.0]
    - [7.69, 2.79]
  - - [7.69, 3.86]
    - [7.69, 9.0]
  - - [10.7, 0.0]
    - [10.7, 9.0]
  obstacles:
  - shape: box
    center: [9.72, 1.76]
    size: [1.5, 0.71, 0.76]
    yaw_deg: 46.5
    color: '#8f3b2e'
  - shape: box
    center: [6.57, 5.64]
    size: [1.42, 0.66, 0.77]
    yaw_deg: 161.7
    color: '#3d5a40'
  - shape: box
    center: [0.79, 5.33]
    size: [0.45, 0.54, 0.97]
    yaw_deg: 110.4
    color: '#8f3b2e'
  - shape: box
    center: [0.3, 1.17]
    size: [1.14, 0.39, 1.48]
    yaw_deg: 88.2
    color: '#5c3b24'
episodes:
- id: train-018/000
  start: [0.88, 1.62]
  start_heading_deg: 22.6
  goal: [5.12, 6.73]
- id: train-018/001
  start: [7.28, 6.88]
  start_heading_deg: 60.2
  goal: [0.78, 0.88]
- id: train-018/002
  start: [0.93, 3.53]
  start_heading_deg: 24.9
  goal: [5.68, 3.62]
- id: train-018/003
  start: [2.88, 1.18]
  start_heading_deg: 85.1
  goal: [8.33, 5.88]
- id: train-018/004
  start: [5.48, 2.93]
  start_heading_deg: 169.9
  goal: [8.18, 8.22]
- id: train-018/005
  start: [9.03, 6.33]
  start_heading_deg: -105.2
  goal: [7.33, 3.68]
- id: train-018/006
  start: [3.98, 3.08]
  start_heading_deg: 4.9
  goal: [9.68, 2.73]
- id: train-018/007
  start: [0.88, 1.33]
  start_heading_deg: -21.4
  goal: [5.38, 6.28]
- id: train-018/008
  start: [1.53, 5.48]
  start_heading_deg: 159.5
  goal: [5.08, 1.23]
- id: train-018/009
  start: [6.28, 2.53]
  start_heading_deg: -30.7
  goal: [3.83, 3.68]
- id: train-018/010
  start: [6.62, 2.73]
  start_heading_deg: -10.4
  goal: [0.53, 8.03]
- id: train-018/011
  start: [3.73, 2.18]
  start_heading_deg: 39.6
  goal: [1.88, 7.03]
- id: train-018/012
  start: [2.18, 3.73]
  start_heading_deg: -42.9
  goal: [7.23, 3.83]
- id: train-018/013
  start: [6.18, 0.48]
  start_heading_deg: 41.1
  goal: [0.73, 8.08]
- id: train-018/014
  start: [5.58, 7.62]
  start_heading_deg: -108.4
  goal: [0.43, 2.12]
- id: train-018/015
  start: [4.62, 4.73]
  start_heading_deg: -16.7
  goal: [1.12, 3.23]
- id: train-018/016
  start: [2.68, 3.43]
  start_heading_deg: 107.2
  goal: [9.62, 3.83]
- id: train-018/017
  start: [5.33, 3.28]
  start_heading_deg: 177.0
  goal: [8.72, 7.62]
- id: train-018/018
  start: [6.23, 2.43]
  start_heading_deg: 152.7
  goal: [8.33, 0.53]
- id: train-018/019
  start: [5.68, 2.73]
  start_heading_deg: -109.1
  goal: [8.33, 8.03]
- id: train-018/020
  start: [8.62, 1.58]
  start_heading_deg: 105.3
  goal: [0.98, 1.33]
- id: train-018/021
  start: [3.83, 5.83]
  start_heading_deg: 169.3
  goal: [2.33, 7.53]
- id: train-018/022
  start: [2.38, 5.23]
  start_heading_deg: -112.7
  goal: [3.88, 1.48]
- id: train-018/023
  start: [8.22, 2.93]
  start_heading_deg: 59.2
  goal: [6.83, 1.28]
- id: train-018/024
  start: [5.12, 0.83]
  start_heading_deg: 176.3
  goal: [5.28, 8.68]
