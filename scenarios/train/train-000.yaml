# generated: askhelp scenarios generate --style train --seed 101 (scene 0)
format: askhelp-scenario/1
name: train-000
split: train
scene:
  size: [10.7, 10.0]
  wall_height: 2.5
  wall_thickness: 0.15
  floor_color: '#7a4e2d'
  wall_color: '#e8e0d0'
  ceiling_color: '#f2efe8'
  floor_texture: {kind: planks, color2: '#8f5c35', scale: 1.0}
  walls:
  - - [0.0, 0.0]
    - [10.7, 0.0]
  - - [0.0, 3.77]
    - [1.07, 3.77]
  - - [2.18, 3.77]
    - [4.04, 3.77]
  - - [5.26, 3.77]
    - [9.04, 3.77]
  - - [10.23, 3.77]
    - [10.7, 3.77]
  - - [0.0, 6.46]
    - [0.63, 6.46]
  - - [2.13, 6.46]
    - [2.86, 6.46]
  - - [6.75, 7.16]
    - [8.27, 7.16]
  - - [9.53, 7.16]
    - [10.7, 7.16]
  - - [2.86, 7.4]
    - [6.75, 7.4]
  - - [0.0, 10.0]
    - [10.7, 10.0]
  - - [0.0, 0.0]
    - [0.0, 10.0]
  - - [2.86, 3.77]
    - [2.86, 4.71]
  - - [2.86, 5.88]
    - [2.86, 8.47]
  - - [2.86, 9.52]
    - [2.86, 10.0]
  - - [2.97, 0.0]
    - [2.97, 1.28]
  - - [2.97, 2.52]
    - [2.97, 3.77]
  - - [5.79, 0.0]
    - [5.79, 2.08]
  - - [5.79, 3.27]
    - [5.79, 3.77]
  - - [6.75, 3.77]
    - [6.75, 5.16]
  - - [6.75, 6.34]
    - [6.75, 8.39]
  - - [6.75, 9.43]
    - [6.75, 10.0]
  - - [7.45, 0.0]
    - [7.45, 0.65]
  - - [7.45, 3.34]
    - [7.45, 3.77]
  - - [10.7, 0.0]
    - [10.7, 10.0]
  obstacles:
  - shape: box
    center: [5.81, 7.92]
    size: [0.48, 0.52, 0.95]
    yaw_deg: 154.0
    color: '#8f3b2e'
  - shape: box
    center: [4.76, 9.35]
    size: [0.53, 0.49, 0.87]
    yaw_deg: 54.3
    color: '#a67b5b'
  - shape: cylinder
    center: [5.72, 4.3]
    radius: 0.24
    height: 0.89
    color: '#3d5a40'
  - shape: cylinder
    center: [6.85, 0.39]
    radius: 0.18
    height: 0.77
    color: '#6b4f3a'
episodes:
- id: train-000/000
  start: [5.78, 6.43]
  start_heading_deg: 4.9
  goal: [8.68, 1.58]
- id: train-000/001
  start: [4.03, 0.73]
  start_heading_deg: 33.9
  goal: [0.53, 0.43]
- id: train-000/002
  start: [3.68, 6.53]
  start_heading_deg: 78.1
  goal: [0.68, 8.33]
- id: train-000/003
  start: [6.38, 8.12]
  start_heading_deg: 159.9
  goal: [8.83, 1.62]
- id: train-000/004
  start: [7.28, 4.38]
  start_heading_deg: -6.1
  goal: [0.62, 0.88]
- id: train-000/005
  start: [5.53, 9.53]
  start_heading_deg: -8.4
  goal: [1.33, 1.03]
- id: train-000/006
  start: [9.12, 8.72]
  start_heading_deg: 14.2
  goal: [3.53, 6.38]
- id: train-000/007
  start: [5.43, 0.93]
  start_heading_deg: 76.0
  goal: [3.48, 2.68]
- id: train-000/008
  start: [6.68, 1.48]
  start_heading_deg: 103.5
  goal: [7.23, 4.98]
- id: train-000/009
  start: [4.78, 3.33]
  start_heading_deg: -65.2
  goal: [4.03, 4.23]
- id: train-000/010
  start: [5.23, 8.18]
  start_heading_deg: -97.6
  goal: [8.53, 1.43]
- id: train-000/011
  start: [1.78, 5.38]
  start_heading_deg: 1.0
  goal: [5.93, 9.62]
- id: train-000/012
  start: [8.88, 0.48]
  start_heading_deg: 154.8
  goal: [4.83, 1.62]
- id: train-000/013
  start: [7.53, 2.58]
  start_heading_deg: 159.0
  goal: [10.08, 8.72]
- id: train-000/014
  start: [3.23, 8.08]
  start_heading_deg: -10.0
  goal: [1.93, 5.62]
- id: train-000/015
  start: [7.43, 1.33]
  start_heading_deg: -16.9
  goal: [5.83, 2.73]
- id: train-000/016
  start: [2.58, 3.28]
  start_heading_deg: 63.1
  goal: [8.93, 6.83]
- id: train-000/017
  start: [3.88, 8.93]
  start_heading_deg: -72.0
  goal: [7.38, 5.73]
- id: train-000/018
  start: [0.38, 0.33]
  start_heading_deg: -176.2
  goal: [8.68, 4.28]
- id: train-000/019
  start: [1.93, 4.23]
  start_heading_deg: 8.1
  goal: [8.12, 1.88]
- id: train-000/020
  start: [2.02, 1.83]
  start_heading_deg: -46.1
  goal: [7.08, 9.18]
- id: train-000/021
  start: [4.08, 8.58]
  start_heading_deg: 124.2
  goal: [5.18, 0.62]
- id: train-000/022
  start: [3.98, 4.78]
  start_heading_deg: 109.9
  goal: [2.43, 4.23]
- id: train-000/023
  start: [8.78, 7.68]
  start_heading_deg: -170.3
  goal: [5.08, 0.73]
- id: train-000/024
  start: [4.93, 0.58]
  start_heading_deg: 41.2
  goal: [9.93, 1.33]
