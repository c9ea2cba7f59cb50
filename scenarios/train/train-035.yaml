# generated: askhelp scenarios generate --style train --seed 101 (scene 35)
format: askhelp-scenario/1
name: train-035
split: train
scene:
  size: [11.4, 9.5]
  wall_height: 2.5
  wall_thickness: 0.15
  floor_color: '#9c6b3c'
  wall_color: '#e4e4e0'
  ceiling_color: '#ece6da'
  floor_texture: {kind: planks, color2: '#7f5731', scale: 1.0}
  wall_texture: {kind: stripes, color2: '#babab7', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [11.4, 0.0]
  - - [0.0, 4.47]
    - [2.44, 4.47]
  - - [3.72, 4.47]
    - [4.1, 4.47]
  - - [5.54, 4.73]
    - [6.28, 4.73]
  - - [7.53, 4.73]
    - [8.77, 4.73]
  - - [10.04, 4.73]
    - [11.4, 4.73]
  - - [0.0, 5.82]
    - [2.5, 5.82]
  - - [3.7, 5.82]
    - [4.1, 5.82]
  - - [5.54, 6.28]
    - [6.53, 6.28]
  - - [7.79, 6.28]
    - [9.21, 6.28]
  - - [10.25, 6.28]
    - [11.4, 6.28]
  - - [0.0, 9.5]
    - [11.4, 9.5]
  - - [0.0, 0.0]
    - [0.0, 9.5]
  - - [4.1, 0.0]
    - [4.1, 2.77]
  - - [4.1, 3.98]
    - [4.1, 7.37]
  - - [4.1, 8.52]
    - [4.1, 9.5]
  - - [5.54, 0.0]
    - [5.54, 2.58]
  - - [5.54, 3.77]
    - [5.54, 7.71]
  - - [5.54, 8.76]
    - [5.54, 9.5]
  - - [8.22, 6.28]
    - [8.22, 7.04]
  - - [8.22, 8.27]
    - [8.22, 9.5]
  - - [8.37, 0.0]
    - [8.37, 0.97]
  - - [8.37, 4.42]
    - [8.37, 4.73]
  - - [11.4, 0.0]
    - [11.4, 9.5]
  obstacles:
  - shape: box
    center: [9.67, 0.32]
    size: [1.35, 0.43, 1.77]
    yaw_deg: -0.6
    color: '#6b4f3a'
  - shape: cylinder
    center: [9.86, 3.57]
    radius: 0.26
    height: 1.2
    color: '#5c3b24'
  - shape: box
    center: [7.01, 0.64]
    size: [2.05, 1.07, 0.57]
    yaw_deg: 2.0
    color: '#7b4a2a'
  - shape: cylinder
    center: [1.42, 8.28]
    radius: 0.16
    height: 0.82
    color: '#8f3b2e'
episodes:
- id: train-035/000
  start: [5.43, 3.38]
  start_heading_deg: 21.6
  goal: [2.62, 7.18]
- id: train-035/001
  start: [9.53, 1.23]
  start_heading_deg: 51.1
  goal: [5.03, 1.73]
- id: train-035/002
  start: [3.62, 2.02]
  start_heading_deg: 148.8
  goal: [6.68, 1.48]
- id: train-035/003
  start: [10.43, 8.47]
  start_heading_deg: -102.0
  goal: [4.08, 3.58]
- id: train-035/004
  start: [4.73, 4.58]
  start_heading_deg: -80.3
  goal: [10.28, 8.38]
- id: train-035/005
  start: [4.53, 2.12]
  start_heading_deg: -136.1
  goal: [1.98, 5.43]
- id: train-035/006
  start: [1.53, 3.38]
  start_heading_deg: -94.7
  goal: [8.68, 9.18]
- id: train-035/007
  start: [1.62, 3.68]
  start_heading_deg: -174.9
  goal: [9.38, 8.22]
- id: train-035/008
  start: [8.03, 4.17]
  start_heading_deg: -161.0
  goal: [3.38, 8.62]
- id: train-035/009
  start: [8.33, 3.78]
  start_heading_deg: 96.8
  goal: [10.53, 3.43]
- id: train-035/010
  start: [2.02, 3.98]
  start_heading_deg: -163.6
  goal: [5.93, 1.68]
- id: train-035/011
  start: [5.23, 0.83]
  start_heading_deg: -3.0
  goal: [3.03, 2.62]
- id: train-035/012
  start: [11.03, 4.08]
  start_heading_deg: -17.0
  goal: [2.93, 6.18]
- id: train-035/013
  start: [2.02, 3.73]
  start_heading_deg: -77.8
  goal: [1.18, 7.98]
- id: train-035/014
  start: [3.18, 1.38]
  start_heading_deg: -120.4
  goal: [4.42, 1.98]
- id: train-035/015
  start: [10.28, 1.18]
  start_heading_deg: 44.9
  goal: [10.48, 5.58]
- id: train-035/016
  start: [10.83, 5.68]
  start_heading_deg: -14.1
  goal: [4.83, 5.62]
- id: train-035/017
  start: [6.33, 3.68]
  start_heading_deg: -111.2
  goal: [1.73, 6.73]
- id: train-035/018
  start: [6.48, 5.53]
  start_heading_deg: 68.3
  goal: [5.18, 7.88]
- id: train-035/019
  start: [0.38, 4.08]
  start_heading_deg: 114.9
  goal: [10.08, 7.83]
- id: train-035/020
  start: [2.98, 5.33]
  start_heading_deg: 10.3
  goal: [5.98, 5.53]
- id: train-035/021
  start: [6.68, 5.88]
  start_heading_deg: -56.8
  goal: [2.73, 2.83]
- id: train-035/022
  start: [2.88, 6.78]
  start_heading_deg: -92.0
  goal: [5.98, 7.43]
- id: train-035/023
  start: [3.43, 1.12]
  start_heading_deg: -99.0
  goal: [1.88, 2.27]
- id: train-035/024
  start: [1.03, 3.93]
  start_heading_deg: 150.2
  goal: [2.98, 7.88]
