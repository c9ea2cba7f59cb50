# generated: askhelp scenarios generate --style train --seed 101 (scene 14)
format: askhelp-scenario/1
name: train-014
split: train
scene:
  size: [13.3, 8.8]
  wall_height: 2.5
  wall_thickness: 0.15
  floor_color: '#5d6166'
  wall_color: '#cdbb9e'
  ceiling_color: '#ece6da'
  floor_texture: {kind: planks, color2: '#6d7278', scale: 1.0}
  wall_texture: {kind: stripes, color2: '#a89981', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [13.3, 0.0]
  - - [0.0, 2.61]
    - [2.97, 2.61]
  - - [6.87, 2.65]
    - [7.2, 2.65]
  - - [9.04, 2.65]
    - [9.92, 2.65]
  - - [2.97, 2.73]
    - [6.87, 2.73]
  - - [9.92, 2.83]
    - [11.07, 2.83]
  - - [12.08, 2.83]
    - [13.3, 2.83]
  - - [0.0, 5.39]
    - [0.78, 5.39]
  - - [1.95, 5.39]
    - [5.1, 5.39]
  - - [6.42, 5.39]
    - [6.87, 5.39]
  - - [6.87, 5.54]
    - [7.86, 5.54]
  - - [9.12, 5.54]
    - [10.56, 5.54]
  - - [11.59, 5.54]
    - [13.3, 5.54]
  - - [0.0, 8.8]
    - [13.3, 8.8]
  - - [0.0, 0.0]
    - [0.0, 8.8]
  - - [2.64, 5.39]
    - [2.64, 5.92]
  - - [2.64, 7.95]
    - [2.64, 8.8]
  - - [2.97, 0.0]
    - [2.97, 0.3]
  - - [2.97, 1.33]
    - [2.97, 5.39]
  - - [4.24, 5.39]
    - [4.24, 6.77]
  - - [4.24, 7.96]
    - [4.24, 8.8]
  - - [6.87, 0.0]
    - [6.87, 1.05]
  - - [6.87, 2.31]
    - [6.87, 3.53]
  - - [6.87, 4.9]
    - [6.87, 6.88]
  - - [6.87, 8.06]
    - [6.87, 8.8]
  - - [9.61, 5.54]
    - [9.61, 7.18]
  - - [9.61, 8.39]
    - [9.61, 8.8]
  - - [9.92, 0.0]
    - [9.92, 0.3]
  - - [9.92, 2.35]
    - [9.92, 5.54]
  - - [13.3, 0.0]
    - [13.3, 8.8]
  obstacles:
  - shape: box
    center: [12.02, 4.03]
    size: [0.45, 0.53, 0.94]
    yaw_deg: 117.3
    color: '#4a3526'
  - shape: cylinder
    center: [7.83, 3.76]
    radius: 0.2
    height: 0.5
    color: '#5a6270'
  - shape: cylinder
    center: [8.82, 1.21]
    radius: 0.16
    height: 0.78
    color: '#4a3526'
  - shape: box
    center: [8.6, 0.27]
    size: [1.02, 0.32, 1.67]
    yaw_deg: -1.4
    color: '#3f2f25'
  - shape: cylinder
    center: [3.37, 8.08]
    radius: 0.22
    height: 1.25
    color: '#7b4a2a'
  - shape: cylinder
    center: [5.9, 7.6]
    radius: 0.17
    height: 0.97
    color: '#3d5a40'
  - shape: cylinder
    center: [5.12, 6.58]
    radius: 0.26
    height: 0.62
    color: '#8f3b2e'
  - shape: box
    center: [3.23, 4.07]
    size: [1.57, 0.31, 1.95]
    yaw_deg: 90.6
    color: '#8f3b2e'
  - shape: cylinder
    center: [5.74, 3.75]
    radius: 0.19
    height: 1.01
    color: '#8f3b2e'
episodes:
- id: train-014/000
  start: [1.83, 3.62]
  start_heading_deg: 28.9
  goal: [5.62, 5.12]
- id: train-014/001
  start: [2.62, 1.18]
  start_heading_deg: 93.3
  goal: [6.43, 7.12]
- id: train-014/002
  start: [11.58, 4.33]
  start_heading_deg: 139.5
  goal: [7.23, 1.78]
- id: train-014/003
  start: [5.12, 8.28]
  start_heading_deg: -87.8
  goal: [1.68, 8.18]
- id: train-014/004
  start: [7.68, 7.73]
  start_heading_deg: 102.1
  goal: [6.28, 8.33]
- id: train-014/005
  start: [3.62, 3.98]
  start_heading_deg: -65.1
  goal: [4.83, 0.62]
- id: train-014/006
  start: [7.18, 1.38]
  start_heading_deg: -58.1
  goal: [1.03, 6.38]
- id: train-014/007
  start: [12.88, 6.93]
  start_heading_deg: -115.6
  goal: [6.08, 4.17]
- id: train-014/008
  start: [4.83, 4.38]
  start_heading_deg: -90.0
  goal: [2.23, 4.53]
- id: train-014/009
  start: [5.23, 3.12]
  start_heading_deg: -2.8
  goal: [0.98, 5.78]
- id: train-014/010
  start: [7.28, 5.08]
  start_heading_deg: -93.6
  goal: [5.12, 0.43]
- id: train-014/011
  start: [4.12, 3.38]
  start_heading_deg: -152.1
  goal: [12.88, 3.62]
- id: train-014/012
  start: [5.88, 6.73]
  start_heading_deg: 129.7
  goal: [4.12, 4.93]
- id: train-014/013
  start: [7.48, 3.48]
  start_heading_deg: -67.6
  goal: [11.48, 2.58]
- id: train-014/014
  start: [11.98, 6.93]
  start_heading_deg: 38.4
  goal: [8.47, 5.88]
- id: train-014/015
  start: [11.78, 3.38]
  start_heading_deg: -58.9
  goal: [8.78, 2.27]
- id: train-014/016
  start: [3.43, 7.58]
  start_heading_deg: 98.2
  goal: [2.68, 1.07]
- id: train-014/017
  start: [7.58, 4.23]
  start_heading_deg: 0.9
  goal: [5.43, 0.98]
- id: train-014/018
  start: [3.18, 6.38]
  start_heading_deg: 167.4
  goal: [5.08, 1.62]
- id: train-014/019
  start: [6.38, 6.58]
  start_heading_deg: -63.9
  goal: [12.53, 6.08]
- id: train-014/020
  start: [6.38, 6.93]
  start_heading_deg: -19.8
  goal: [8.93, 3.38]
- id: train-014/021
  start: [3.23, 6.48]
  start_heading_deg: -54.5
  goal: [7.18, 3.58]
- id: train-014/022
  start: [4.62, 6.83]
  start_heading_deg: 46.7
  goal: [1.58, 3.53]
- id: train-014/023
  start: [6.18, 6.08]
  start_heading_deg: -128.0
  goal: [11.08, 7.28]
- id: train-014/024
  start: [4.78, 4.23]
  start_heading_deg: -164.7
  goal: [1.48, 8.43]
