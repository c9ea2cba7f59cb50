# generated: askhelp scenarios generate --style train --seed 101 (scene 21)
format: askhelp-scenario/1
name: train-021
split: train
scene:
  size: [11.5, 9.5]
  wall_height: 2.5
  wall_thickness: 0.15
  floor_color: '#b5aa98'
  wall_color: '#d7c4a8'
  ceiling_color: '#ece6da'
  floor_texture: {kind: noise, color2: '#948b7c', scale: 1.0}
  walls:
  - - [0.0, 0.0]
    - [11.5, 0.0]
  - - [6.34, 3.12]
    - [9.42, 3.12]
  - - [10.64, 3.12]
    - [11.5, 3.12]
  - - [0.0, 3.43]
    - [0.37, 3.43]
  - - [1.47, 3.43]
    - [4.11, 3.43]
  - - [6.02, 3.43]
    - [6.34, 3.43]
  - - [6.34, 6.55]
    - [7.7, 6.55]
  - - [10.4, 6.55]
    - [11.5, 6.55]
  - - [0.0, 6.66]
    - [0.97, 6.66]
  - - [2.1, 6.66]
    - [4.32, 6.66]
  - - [5.51, 6.66]
    - [6.34, 6.66]
  - - [0.0, 9.5]
    - [11.5, 9.5]
  - - [0.0, 0.0]
    - [0.0, 9.5]
  - - [2.91, 6.66]
    - [2.91, 7.03]
  - - [2.91, 9.02]
    - [2.91, 9.5]
  - - [3.08, 0.0]
    - [3.08, 0.87]
  - - [3.08, 2.81]
    - [3.08, 3.43]
  - - [3.19, 3.43]
    - [3.19, 5.1]
  - - [3.19, 6.32]
    - [3.19, 6.66]
  - - [6.34, 0.0]
    - [6.34, 7.27]
  - - [6.34, 8.39]
    - [6.34, 9.5]
  - - [11.5, 0.0]
    - [11.5, 9.5]
  obstacles:
  - shape: cylinder
    center: [8.16, 8.86]
    radius: 0.17
    height: 1.08
    color: '#5c3b24'
  - shape: box
    center: [11.21, 8.42]
    size: [1.79, 0.38, 1.91]
    yaw_deg: 92.1
    color: '#7b4a2a'
  - shape: box
    center: [8.03, 7.42]
    size: [0.97, 0.76, 0.75]
    yaw_deg: 31.1
    color: '#5c3b24'
  - shape: box
    center: [9.78, 8.58]
    size: [1.13, 0.75, 0.73]
    yaw_deg: 12.3
    color: '#5a6270'
  - shape: box
    center: [7.67, 5.79]
    size: [0.53, 0.46, 0.91]
    yaw_deg: 161.2
    color: '#a67b5b'
  - shape: box
    center: [6.67, 2.39]
    size: [1.05, 0.44, 1.86]
    yaw_deg: 90.6
    color: '#5c3b24'
  - shape: box
    center: [1.38, 5.27]
    size: [1.35, 0.86, 0.76]
    yaw_deg: 21.1
    color: '#4a3526'
  - shape: cylinder
    center: [1.77, 1.84]
    radius: 0.18
    height: 1.16
    color: '#5c3b24'
episodes:
- id: train-021/000
  start: [10.03, 5.58]
  start_heading_deg: -67.3
  goal: [5.03, 2.73]
- id: train-021/001
  start: [6.88, 5.12]
  start_heading_deg: -112.7
  goal: [4.88, 7.12]
- id: train-021/002
  start: [7.23, 6.08]
  start_heading_deg: -9.6
  goal: [3.78, 5.83]
- id: train-021/003
  start: [6.03, 7.73]
  start_heading_deg: -59.8
  goal: [10.03, 5.08]
- id: train-021/004
  start: [9.28, 5.03]
  start_heading_deg: 158.6
  goal: [4.83, 2.68]
- id: train-021/005
  start: [10.28, 4.78]
  start_heading_deg: -3.9
  goal: [4.62, 2.33]
- id: train-021/006
  start: [2.98, 5.83]
  start_heading_deg: -121.1
  goal: [3.58, 1.58]
- id: train-021/007
  start: [9.47, 1.48]
  start_heading_deg: -168.4
  goal: [7.03, 7.68]
- id: train-021/008
  start: [5.43, 8.78]
  start_heading_deg: 76.6
  goal: [6.73, 4.83]
- id: train-021/009
  start: [3.98, 7.83]
  start_heading_deg: 32.4
  goal: [2.02, 0.33]
- id: train-021/010
  start: [4.93, 4.42]
  start_heading_deg: -34.7
  goal: [0.48, 2.93]
- id: train-021/011
  start: [3.28, 7.62]
  start_heading_deg: 12.1
  goal: [0.48, 4.17]
- id: train-021/012
  start: [2.33, 5.78]
  start_heading_deg: 159.6
  goal: [0.62, 2.62]
- id: train-021/013
  start: [9.58, 5.38]
  start_heading_deg: -100.2
  goal: [7.38, 0.98]
- id: train-021/014
  start: [5.83, 2.27]
  start_heading_deg: 53.1
  goal: [9.68, 5.43]
- id: train-021/015
  start: [6.98, 8.28]
  start_heading_deg: -165.0
  goal: [10.33, 2.23]
- id: train-021/016
  start: [5.38, 7.33]
  start_heading_deg: -10.2
  goal: [0.48, 1.07]
- id: train-021/017
  start: [9.03, 5.28]
  start_heading_deg: -175.8
  goal: [0.38, 6.08]
- id: train-021/018
  start: [2.38, 8.72]
  start_heading_deg: 76.7
  goal: [3.88, 1.73]
- id: train-021/019
  start: [2.12, 5.88]
  start_heading_deg: -10.4
  goal: [2.38, 3.08]
- id: train-021/020
  start: [4.23, 7.62]
  start_heading_deg: 14.5
  goal: [10.43, 1.73]
- id: train-021/021
  start: [8.33, 6.48]
  start_heading_deg: 102.0
  goal: [5.33, 4.38]
- id: train-021/022
  start: [6.68, 8.18]
  start_heading_deg: -25.6
  goal: [8.22, 5.98]
- id: train-021/023
  start: [8.72, 3.68]
  start_heading_deg: 28.3
  goal: [3.68, 5.48]
- id: train-021/024
  start: [4.88, 6.73]
  start_heading_deg: -179.4
  goal: [8.62, 2.43]
