# generated: askhelp scenarios generate --style train --seed 101 (scene 31)
format: askhelp-scenario/1
name: train-031
split: train
scene:
  size: [9.4, 9.2]
  wall_height: 2.5
  wall_thickness: 0.15
  floor_color: '#5d6166'
  wall_color: '#d9cbb0'
  ceiling_color: '#f2efe8'
  floor_texture: {kind: planks, color2: '#6d7278', scale: 1.0}
  wall_texture: {kind: stripes, color2: '#b1a690', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [9.4, 0.0]
  - - [5.93, 3.07]
    - [7.26, 3.07]
  - - [8.54, 3.07]
    - [9.4, 3.07]
  - - [2.95, 3.32]
    - [3.53, 3.32]
  - - [4.75, 3.32]
    - [5.93, 3.32]
  - - [0.0, 4.62]
    - [0.41, 4.62]
  - - [2.65, 4.62]
    - [2.95, 4.62]
  - - [2.95, 6.12]
    - [3.54, 6.12]
  - - [4.73, 6.12]
    - [9.4, 6.12]
  - - [0.0, 6.18]
    - [1.1, 6.18]
  - - [2.19, 6.18]
    - [2.95, 6.18]
  - - [0.0, 9.2]
    - [9.4, 9.2]
  - - [0.0, 0.0]
    - [0.0, 9.2]
  - - [2.95, 0.0]
    - [2.95, 7.53]
  - - [2.95, 8.72]
    - [2.95, 9.2]
  - - [5.93, 0.0]
    - [5.93, 0.43]
  - - [5.93, 2.4]
    - [5.93, 4.43]
  - - [5.93, 5.56]
    - [5.93, 6.12]
  - - [6.78, 6.12]
    - [6.78, 6.56]
  - - [6.78, 8.12]
    - [6.78, 9.2]
  - - [9.4, 0.0]
    - [9.4, 9.2]
  obstacles:
  - shape: box
    center: [8.63, 7.31]
    size: [1.91, 1.32, 0.6]
    yaw_deg: 88.2
    color: '#3f2f25'
  - shape: cylinder
    center: [5.6, 6.49]
    radius: 0.26
    height: 1.09
    color: '#5a6270'
  - shape: box
    center: [6.67, 0.5]
    size: [0.49, 0.49, 0.94]
    yaw_deg: 82.6
    color: '#7b4a2a'
  - shape: cylinder
    center: [7.67, 1.21]
    radius: 0.23
    height: 0.71
    color: '#4a3526'
  - shape: cylinder
    center: [4.75, 0.74]
    radius: 0.3
    height: 0.77
    color: '#6b4f3a'
episodes:
- id: train-031/000
  start: [6.48, 7.53]
  start_heading_deg: 165.7
  goal: [5.08, 5.48]
- id: train-031/001
  start: [6.62, 2.02]
  start_heading_deg: -109.7
  goal: [1.12, 7.28]
- id: train-031/002
  start: [7.18, 5.62]
  start_heading_deg: -72.1
  goal: [6.18, 1.53]
- id: train-031/003
  start: [1.88, 6.58]
  start_heading_deg: 52.7
  goal: [1.83, 8.47]
- id: train-031/004
  start: [6.33, 5.38]
  start_heading_deg: -7.4
  goal: [1.88, 5.58]
- id: train-031/005
  start: [3.58, 6.98]
  start_heading_deg: 18.4
  goal: [1.33, 4.98]
- id: train-031/006
  start: [8.68, 8.53]
  start_heading_deg: 150.0
  goal: [8.93, 5.48]
- id: train-031/007
  start: [6.23, 6.93]
  start_heading_deg: -78.2
  goal: [7.78, 2.73]
- id: train-031/008
  start: [5.03, 2.18]
  start_heading_deg: -27.6
  goal: [2.33, 4.08]
- id: train-031/009
  start: [8.97, 4.98]
  start_heading_deg: 109.1
  goal: [3.38, 8.68]
- id: train-031/010
  start: [2.33, 4.42]
  start_heading_deg: 81.0
  goal: [4.83, 5.28]
- id: train-031/011
  start: [2.58, 1.83]
  start_heading_deg: 174.8
  goal: [3.43, 7.73]
- id: train-031/012
  start: [3.98, 4.83]
  start_heading_deg: 48.4
  goal: [1.93, 7.53]
- id: train-031/013
  start: [5.73, 0.88]
  start_heading_deg: -111.4
  goal: [6.88, 7.12]
- id: train-031/014
  start: [5.12, 3.88]
  start_heading_deg: -4.6
  goal: [0.48, 8.22]
- id: train-031/015
  start: [1.03, 4.73]
  start_heading_deg: -159.5
  goal: [7.48, 1.78]
- id: train-031/016
  start: [4.48, 4.58]
  start_heading_deg: 140.8
  goal: [1.12, 5.68]
- id: train-031/017
  start: [0.38, 3.88]
  start_heading_deg: 164.6
  goal: [3.73, 1.78]
- id: train-031/018
  start: [3.38, 5.73]
  start_heading_deg: 150.3
  goal: [3.48, 7.88]
- id: train-031/019
  start: [7.88, 8.72]
  start_heading_deg: -172.9
  goal: [8.12, 4.42]
- id: train-031/020
  start: [1.93, 4.42]
  start_heading_deg: 7.3
  goal: [8.68, 2.68]
- id: train-031/021
  start: [4.93, 4.73]
  start_heading_deg: -96.0
  goal: [2.08, 1.78]
- id: train-031/022
  start: [5.23, 4.17]
  start_heading_deg: -154.2
  goal: [8.22, 2.98]
- id: train-031/023
  start: [4.38, 4.42]
  start_heading_deg: -3.4
  goal: [8.18, 1.78]
- id: train-031/024
  start: [1.93, 7.03]
  start_heading_deg: 67.5
  goal: [4.03, 6.08]
