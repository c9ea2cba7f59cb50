# generated: askhelp scenarios generate --style train --seed 101 (scene 26)
format: askhelp-scenario/1
name: train-026
split: train
scene:
  size: [10.4, 10.5]
  wall_height: 2.5
  wall_thickness: 0.15
  floor_color: '#a0785a'
  wall_color: '#d7c4a8'
  ceiling_color: '#f7f7f7'
  floor_texture: {kind: planks, color2: '#836249', scale: 1.0}
  wall_texture: {kind: noise, color2: '#b0a089', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [10.4, 0.0]
  - - [0.0, 3.71]
    - [2.66, 3.71]
  - - [3.9, 3.71]
    - [4.33, 3.71]
  - - [4.33, 4.55]
    - [5.36, 4.55]
  - - [6.6, 4.55]
    - [8.36, 4.55]
  - - [9.42, 4.55]
    - [10.4, 4.55]
  - - [0.0, 7.11]
    - [1.8, 7.11]
  - - [2.87, 7.11]
    - [4.33, 7.11]
  - - [4.33, 7.89]
    - [4.89, 7.89]
  - - [6.09, 7.89]
    - [8.31, 7.89]
  - - [10.08, 7.89]
    - [10.4, 7.89]
  - - [0.0, 10.5]
    - [10.4, 10.5]
  - - [0.0, 0.0]
    - [0.0, 10.5]
  - - [4.33, 0.0]
    - [4.33, 1.81]
  - - [4.33, 3.0]
    - [4.33, 5.06]
  - - [4.33, 6.1]
    - [4.33, 10.5]
  - - [7.13, 7.89]
    - [7.13, 10.5]
  - - [7.55, 0.0]
    - [7.55, 4.55]
  - - [7.67, 4.55]
    - [7.67, 5.34]
  - - [7.67, 6.41]
    - [7.67, 7.89]
  - - [10.4, 0.0]
    - [10.4, 10.5]
  obstacles:
  - shape: box
    center: [9.68, 6.03]
    size: [0.48, 0.51, 0.92]
    yaw_deg: 32.8
    color: '#8f3b2e'
  - shape: cylinder
    center: [7.14, 7.45]
    radius: 0.15
    height: 1.02
    color: '#a67b5b'
  - shape: box
    center: [10.11, 1.44]
    size: [1.43, 0.38, 1.84]
    yaw_deg: 91.4
    color: '#8f3b2e'
  - shape: box
    center: [8.11, 2.6]
    size: [1.7, 0.91, 0.9]
    yaw_deg: 88.3
    color: '#7b4a2a'
  - shape: cylinder
    center: [6.43, 2.14]
    radius: 0.24
    height: 0.59
    color: '#8f3b2e'
  - shape: box
    center: [6.72, 0.32]
    size: [1.04, 0.43, 1.42]
    yaw_deg: 0.8
    color: '#5c3b24'
  - shape: box
    center: [4.63, 0.76]
    size: [0.96, 0.38, 1.26]
    yaw_deg: 88.3
    color: '#3f2f25'
  - shape: box
    center: [0.69, 8.56]
    size: [2.04, 1.17, 0.64]
    yaw_deg: 90.1
    color: '#5c3b24'
  - shape: cylinder
    center: [2.88, 10.04]
    radius: 0.2
    height: 1.3
    color: '#8c6d4f'
  - shape: box
    center: [1.46, 3.4]
    size: [1.13, 0.41, 1.75]
    yaw_deg: 1.8
    color: '#a67b5b'
  - shape: box
    center: [1.28, 1.08]
    size: [1.53, 0.8, 0.78]
    yaw_deg: 122.0
    color: '#7b4a2a'
episodes:
- id: train-026/000
  start: [2.33, 2.62]
  start_heading_deg: 139.1
  goal: [0.98, 6.68]
- id: train-026/001
  start: [7.08, 4.03]
  start_heading_deg: 120.7
  goal: [3.28, 7.43]
- id: train-026/002
  start: [4.78, 7.28]
  start_heading_deg: -98.2
  goal: [0.73, 9.88]
- id: train-026/003
  start: [5.58, 6.98]
  start_heading_deg: -62.7
  goal: [9.43, 9.68]
- id: train-026/004
  start: [1.18, 5.73]
  start_heading_deg: 22.1
  goal: [1.33, 2.43]
- id: train-026/005
  start: [6.28, 2.88]
  start_heading_deg: -74.0
  goal: [3.03, 9.43]
- id: train-026/006
  start: [3.08, 3.28]
  start_heading_deg: 64.9
  goal: [2.83, 5.68]
- id: train-026/007
  start: [1.28, 4.42]
  start_heading_deg: 0.6
  goal: [3.03, 0.62]
- id: train-026/008
  start: [0.62, 9.88]
  start_heading_deg: -177.6
  goal: [3.18, 6.73]
- id: train-026/009
  start: [10.08, 2.68]
  start_heading_deg: -78.9
  goal: [4.03, 2.12]
- id: train-026/010
  start: [7.88, 3.73]
  start_heading_deg: -110.4
  goal: [2.27, 5.83]
- id: train-026/011
  start: [2.68, 4.48]
  start_heading_deg: -31.1
  goal: [9.12, 3.68]
- id: train-026/012
  start: [2.23, 2.53]
  start_heading_deg: -66.8
  goal: [2.53, 4.38]
- id: train-026/013
  start: [6.62, 9.43]
  start_heading_deg: -148.4
  goal: [3.73, 10.18]
- id: train-026/014
  start: [1.18, 6.18]
  start_heading_deg: -35.9
  goal: [4.67, 3.58]
- id: train-026/015
  start: [8.93, 3.73]
  start_heading_deg: 169.1
  goal: [3.73, 2.18]
- id: train-026/016
  start: [6.33, 3.53]
  start_heading_deg: -22.7
  goal: [0.53, 4.08]
- id: train-026/017
  start: [5.62, 6.08]
  start_heading_deg: -59.9
  goal: [2.23, 9.43]
- id: train-026/018
  start: [9.22, 1.48]
  start_heading_deg: -66.4
  goal: [2.43, 6.38]
- id: train-026/019
  start: [2.38, 7.43]
  start_heading_deg: 18.5
  goal: [1.03, 2.27]
- id: train-026/020
  start: [8.08, 9.88]
  start_heading_deg: -98.7
  goal: [2.27, 4.58]
- id: train-026/021
  start: [5.68, 8.47]
  start_heading_deg: 162.6
  goal: [8.33, 6.28]
- id: train-026/022
  start: [3.62, 8.88]
  start_heading_deg: 44.6
  goal: [9.38, 4.03]
- id: train-026/023
  start: [5.68, 5.18]
  start_heading_deg: -9.1
  goal: [3.12, 3.28]
- id: train-026/024
  start: [3.28, 3.33]
  start_heading_deg: 160.3
  goal: [9.12, 6.58]
