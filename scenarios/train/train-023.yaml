# generated: askhelp scenarios generate --style train --seed 101 (scene 23)
format: askhelp-scenario/1
name: train-023
split: train
scene:
  size: [10.4, 10.9]
  wall_height: 2.5
  wall_thickness: 0.15
  floor_color: '#8b5a2b'
  wall_color: '#c9b79c'
  ceiling_color: '#ece6da'
  floor_texture: {kind: planks, color2: '#a46a32', scale: 1.0}
  wall_texture: {kind: stripes, color2: '#a4967f', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [10.4, 0.0]
  - - [5.23, 3.08]
    - [10.4, 3.08]
  - - [0.0, 4.0]
    - [0.86, 4.0]
  - - [2.05, 4.0]
    - [3.86, 4.0]
  - - [0.0, 7.42]
    - [0.77, 7.42]
  - - [1.82, 7.42]
    - [5.53, 7.42]
  - - [6.61, 7.42]
    - [7.36, 7.42]
  - - [8.39, 7.42]
    - [10.4, 7.42]
  - - [0.0, 10.9]
    - [10.4, 10.9]
  - - [0.0, 0.0]
    - [0.0, 10.9]
  - - [3.39, 7.42]
    - [3.39, 8.01]
  - - [3.39, 9.78]
    - [3.39, 10.9]
  - - [3.86, 0.0]
    - [3.86, 1.2]
  - - [3.86, 2.47]
    - [3.86, 4.83]
  - - [3.86, 6.84]
    - [3.86, 7.42]
  - - [5.23, 0.0]
    - [5.23, 0.89]
  - - [5.23, 2.12]
    - [5.23, 5.9]
  - - [5.23, 6.99]
    - [5.23, 7.42]
  - - [6.91, 7.42]
    - [6.91, 10.9]
  - - [10.4, 0.0]
    - [10.4, 10.9]
  obstacles:
  - shape: cylinder
    center: [4.53, 9.27]
    radius: 0.2
    height: 1.04
    color: '#5a6270'
  - shape: box
    center: [9.41, 4.72]
    size: [1.03, 0.74, 0.75]
    yaw_deg: 91.2
    color: '#4a3526'
  - shape: cylinder
    center: [1.85, 2.82]
    radius: 0.3
    height: 0.65
    color: '#3d5a40'
  - shape: box
    center: [2.6, 1.13]
    size: [0.5, 0.5, 0.97]
    yaw_deg: 27.1
    color: '#6b4f3a'
  - shape: box
    center: [1.46, 0.26]
    size: [1.24, 0.3, 1.47]
    yaw_deg: -2.0
    color: '#3f2f25'
  - shape: cylinder
    center: [1.24, 1.86]
    radius: 0.22
    height: 1.15
    color: '#6b4f3a'
  - shape: box
    center: [3.14, 2.82]
    size: [0.49, 0.55, 0.98]
    yaw_deg: 93.3
    color: '#3d5a40'
episodes:
- id: train-023/000
  start: [1.88, 9.83]
  start_heading_deg: -86.4
  goal: [7.48, 9.93]
- id: train-023/001
  start: [8.03, 2.02]
  start_heading_deg: -116.0
  goal: [6.18, 7.83]
- id: train-023/002
  start: [1.88, 6.58]
  start_heading_deg: 159.8
  goal: [6.58, 9.78]
- id: train-023/003
  start: [7.98, 5.53]
  start_heading_deg: 144.5
  goal: [2.33, 0.43]
- id: train-023/004
  start: [2.43, 2.08]
  start_heading_deg: 65.4
  goal: [8.62, 4.83]
- id: train-023/005
  start: [6.48, 2.62]
  start_heading_deg: 167.3
  goal: [6.93, 6.03]
- id: train-023/006
  start: [6.03, 1.53]
  start_heading_deg: -127.6
  goal: [2.78, 8.93]
- id: train-023/007
  start: [4.73, 5.62]
  start_heading_deg: -143.3
  goal: [7.88, 5.73]
- id: train-023/008
  start: [6.38, 7.83]
  start_heading_deg: -98.4
  goal: [9.88, 10.33]
- id: train-023/009
  start: [2.12, 5.28]
  start_heading_deg: 88.6
  goal: [6.12, 9.47]
- id: train-023/010
  start: [4.12, 8.03]
  start_heading_deg: 63.3
  goal: [2.38, 4.78]
- id: train-023/011
  start: [4.38, 1.07]
  start_heading_deg: 137.4
  goal: [4.08, 10.03]
- id: train-023/012
  start: [8.38, 6.93]
  start_heading_deg: -62.1
  goal: [9.33, 8.83]
- id: train-023/013
  start: [6.73, 0.88]
  start_heading_deg: -170.8
  goal: [6.38, 5.58]
- id: train-023/014
  start: [9.47, 1.03]
  start_heading_deg: 76.3
  goal: [3.23, 6.98]
- id: train-023/015
  start: [2.68, 2.08]
  start_heading_deg: 138.1
  goal: [5.08, 8.72]
- id: train-023/016
  start: [6.03, 0.83]
  start_heading_deg: 1.2
  goal: [7.68, 3.88]
- id: train-023/017
  start: [4.83, 9.73]
  start_heading_deg: -137.8
  goal: [2.27, 10.38]
- id: train-023/018
  start: [8.18, 4.48]
  start_heading_deg: -106.0
  goal: [7.33, 1.62]
- id: train-023/019
  start: [1.98, 4.93]
  start_heading_deg: -95.9
  goal: [7.33, 9.28]
- id: train-023/020
  start: [2.23, 2.18]
  start_heading_deg: 28.3
  goal: [5.78, 3.62]
- id: train-023/021
  start: [7.28, 1.83]
  start_heading_deg: -90.1
  goal: [7.98, 5.18]
- id: train-023/022
  start: [3.33, 6.23]
  start_heading_deg: 127.3
  goal: [1.78, 10.58]
- id: train-023/023
  start: [5.53, 1.98]
  start_heading_deg: -40.7
  goal: [8.62, 8.22]
- id: train-023/024
  start: [7.12, 6.12]
  start_heading_deg: -7.9
  goal: [3.48, 0.93]
