# generated: askhelp scenarios generate --style train --seed 101 (scene 11)
format: askhelp-scenario/1
name: train-011
split: train
scene:
  size: [13.8, 9.4]
  wall_height: 2.5
  wall_thickness: 0.15
  floor_color: '#b5aa98'
  wall_color: '#cfd8cc'
  ceiling_color: '#f2efe8'
  floor_texture: {kind: planks, color2: '#948b7c', scale: 1.0}
  wall_texture: {kind: stripes, color2: '#a9b1a7', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [13.8, 0.0]
  - - [0.0, 2.68]
    - [5.34, 2.68]
  - - [5.34, 2.74]
    - [7.36, 2.74]
  - - [8.47, 2.74]
    - [10.03, 2.74]
  - - [10.03, 3.64]
    - [10.94, 3.64]
  - - [13.0, 3.64]
    - [13.8, 3.64]
  - - [5.34, 4.43]
    - [6.5, 4.43]
  - - [7.61, 4.43]
    - [10.03, 4.43]
  - - [10.03, 5.06]
    - [11.07, 5.06]
  - - [12.31, 5.06]
    - [13.8, 5.06]
  - - [0.0, 5.28]
    - [3.42, 5.28]
  - - [4.57, 5.28]
    - [5.34, 5.28]
  - - [0.0, 6.68]
    - [2.37, 6.68]
  - - [3.51, 6.68]
    - [5.34, 6.68]
  - - [0.0, 9.4]
    - [13.8, 9.4]
  - - [0.0, 0.0]
    - [0.0, 9.4]
  - - [5.34, 0.0]
    - [5.34, 0.32]
  - - [5.34, 1.37]
    - [5.34, 3.04]
  - - [5.34, 4.13]
    - [5.34, 9.4]
  - - [10.03, 0.0]
    - [10.03, 0.51]
  - - [10.03, 1.81]
    - [10.03, 7.13]
  - - [10.03, 8.15]
    - [10.03, 9.4]
  - - [13.8, 0.0]
    - [13.8, 9.4]
  obstacles:
  - shape: cylinder
    center: [13.12, 4.35]
    radius: 0.22
    height: 1.08
    color: '#8f3b2e'
  - shape: box
    center: [11.67, 8.77]
    size: [2.02, 1.06, 0.65]
    yaw_deg: -2.8
    color: '#3d5a40'
  - shape: cylinder
    center: [10.97, 6.11]
    radius: 0.23
    height: 0.68
    color: '#4a3526'
  - shape: box
    center: [13.53, 2.38]
    size: [1.66, 0.33, 1.5]
    yaw_deg: 91.2
    color: '#3d5a40'
  - shape: box
    center: [8.0, 5.68]
    size: [1.13, 0.8, 0.76]
    yaw_deg: 0.8
    color: '#a67b5b'
  - shape: box
    center: [9.75, 5.02]
    size: [0.91, 0.35, 1.61]
    yaw_deg: 92.1
    color: '#8c6d4f'
  - shape: cylinder
    center: [0.44, 7.53]
    radius: 0.16
    height: 0.55
    color: '#3d5a40'
  - shape: box
    center: [3.21, 4.13]
    size: [0.53, 0.53, 0.91]
    yaw_deg: 151.7
    color: '#5c3b24'
  - shape: box
    center: [1.47, 1.18]
    size: [1.03, 0.74, 0.74]
    yaw_deg: 171.6
    color: '#4a3526'
  - shape: box
    center: [3.8, 1.72]
    size: [1.47, 0.8, 0.74]
    yaw_deg: 62.6
    color: '#5c3b24'
episodes:
- id: train-011/000
  start: [3.08, 6.33]
  start_heading_deg: 100.6
  goal: [9.53, 8.62]
- id: train-011/001
  start: [6.18, 6.48]
  start_heading_deg: -104.3
  goal: [0.48, 7.12]
- id: train-011/002
  start: [7.93, 7.98]
  start_heading_deg: -16.1
  goal: [12.43, 0.88]
- id: train-011/003
  start: [4.33, 8.38]
  start_heading_deg: -146.5
  goal: [9.03, 0.78]
- id: train-011/004
  start: [4.67, 3.28]
  start_heading_deg: -22.0
  goal: [2.73, 1.23]
- id: train-011/005
  start: [2.98, 3.08]
  start_heading_deg: 52.0
  goal: [6.78, 0.48]
- id: train-011/006
  start: [5.03, 7.68]
  start_heading_deg: 83.6
  goal: [8.38, 0.78]
- id: train-011/007
  start: [1.98, 3.28]
  start_heading_deg: -77.5
  goal: [7.68, 0.43]
- id: train-011/008
  start: [9.33, 6.12]
  start_heading_deg: -20.5
  goal: [12.93, 7.48]
- id: train-011/009
  start: [8.18, 4.78]
  start_heading_deg: 93.9
  goal: [1.73, 7.88]
- id: train-011/010
  start: [3.18, 8.72]
  start_heading_deg: -162.5
  goal: [6.93, 5.03]
- id: train-011/011
  start: [0.88, 7.62]
  start_heading_deg: 133.5
  goal: [2.68, 3.12]
- id: train-011/012
  start: [0.53, 5.98]
  start_heading_deg: -81.8
  goal: [0.98, 7.62]
- id: train-011/013
  start: [6.18, 7.73]
  start_heading_deg: 55.1
  goal: [5.53, 3.68]
- id: train-011/014
  start: [9.08, 0.43]
  start_heading_deg: 47.8
  goal: [0.62, 3.38]
- id: train-011/015
  start: [9.53, 3.88]
  start_heading_deg: -111.4
  goal: [6.03, 6.83]
- id: train-011/016
  start: [7.33, 7.53]
  start_heading_deg: -138.2
  goal: [5.78, 1.23]
- id: train-011/017
  start: [6.18, 1.33]
  start_heading_deg: -130.5
  goal: [12.18, 6.33]
- id: train-011/018
  start: [9.28, 3.28]
  start_heading_deg: -6.6
  goal: [12.43, 3.98]
- id: train-011/019
  start: [12.08, 5.68]
  start_heading_deg: 163.7
  goal: [9.18, 7.18]
- id: train-011/020
  start: [5.88, 5.53]
  start_heading_deg: 167.1
  goal: [5.83, 1.12]
- id: train-011/021
  start: [5.93, 0.98]
  start_heading_deg: -151.4
  goal: [2.27, 8.03]
- id: train-011/022
  start: [4.73, 4.88]
  start_heading_deg: -156.1
  goal: [4.58, 8.53]
- id: train-011/023
  start: [13.28, 8.78]
  start_heading_deg: 27.2
  goal: [7.93, 2.73]
- id: train-011/024
  start: [3.23, 3.28]
  start_heading_deg: -36.3
  goal: [5.83, 1.07]
