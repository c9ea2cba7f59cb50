# generated: askhelp scenarios generate --style train --seed 101 (scene 10)
format: askhelp-scenario/1
name: train-010
split: train
scene:
  size: [9.8, 10.6]
  wall_height: 2.5
  wall_thickness: 0.15
  floor_color: '#8a8a86'
  wall_color: '#d9cbb0'
  ceiling_color: '#f2efe8'
  floor_texture: {kind: noise, color2: '#71716d', scale: 1.0}
  wall_texture: {kind: noise, color2: '#b1a690', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [9.8, 0.0]
  - - [0.0, 2.82]
    - [1.08, 2.82]
  - - [2.21, 2.82]
    - [4.97, 2.82]
  - - [4.97, 2.88]
    - [5.88, 2.88]
  - - [7.17, 2.88]
    - [9.8, 2.88]
  - - [0.0, 5.43]
    - [1.92, 5.43]
  - - [3.19, 5.43]
    - [4.97, 5.43]
  - - [4.97, 6.59]
    - [6.94, 6.59]
  - - [7.96, 6.59]
    - [9.8, 6.59]
  - - [0.0, 10.6]
    - [9.8, 10.6]
  - - [0.0, 0.0]
    - [0.0, 10.6]
  - - [4.97, 0.0]
    - [4.97, 0.44]
  - - [4.97, 1.63]
    - [4.97, 3.94]
  - - [4.97, 5.11]
    - [4.97, 8.67]
  - - [4.97, 9.75]
    - [4.97, 10.6]
  - - [9.8, 0.0]
    - [9.8, 10.6]
  obstacles:
  - shape: box
    center: [9.04, 8.86]
    size: [2.03, 1.32, 0.56]
    yaw_deg: 90.3
    color: '#8f3b2e'
  - shape: box
    center: [6.92, 5.24]
    size: [0.85, 0.98, 0.73]
    yaw_deg: 165.5
    color: '#a67b5b'
  - shape: box
    center: [8.12, 2.02]
    size: [0.48, 0.54, 0.94]
    yaw_deg: 91.2
    color: '#6b4f3a'
  - shape: cylinder
    center: [3.04, 9.94]
    radius: 0.26
    height: 0.75
    color: '#5c3b24'
  - shape: box
    center: [3.38, 3.66]
    size: [0.83, 0.7, 0.76]
    yaw_deg: 162.2
    color: '#3d5a40'
  - shape: cylinder
    center: [0.95, 3.73]
    radius: 0.19
    height: 1.14
    color: '#8f3b2e'
  - shape: box
    center: [3.03, 0.85]
    size: [1.15, 0.95, 0.75]
    yaw_deg: 79.8
    color: '#5c3b24'
episodes:
- id: train-010/000
  start: [4.23, 6.08]
  start_heading_deg: -118.9
  goal: [8.03, 1.38]
- id: train-010/001
  start: [0.78, 7.08]
  start_heading_deg: -13.9
  goal: [9.12, 5.68]
- id: train-010/002
  start: [8.18, 4.48]
  start_heading_deg: 40.2
  goal: [5.73, 6.12]
- id: train-010/003
  start: [3.23, 4.67]
  start_heading_deg: -62.2
  goal: [4.38, 6.73]
- id: train-010/004
  start: [4.58, 4.83]
  start_heading_deg: -39.4
  goal: [5.58, 2.23]
- id: train-010/005
  start: [4.12, 3.23]
  start_heading_deg: 157.5
  goal: [5.83, 0.62]
- id: train-010/006
  start: [9.28, 10.12]
  start_heading_deg: 130.5
  goal: [8.83, 1.12]
- id: train-010/007
  start: [8.62, 1.88]
  start_heading_deg: 167.9
  goal: [2.43, 7.93]
- id: train-010/008
  start: [3.73, 6.48]
  start_heading_deg: 92.7
  goal: [3.12, 4.38]
- id: train-010/009
  start: [4.58, 4.42]
  start_heading_deg: -39.9
  goal: [3.62, 10.23]
- id: train-010/010
  start: [2.83, 6.08]
  start_heading_deg: -150.1
  goal: [8.03, 4.78]
- id: train-010/011
  start: [7.38, 2.53]
  start_heading_deg: 55.4
  goal: [7.33, 3.68]
- id: train-010/012
  start: [1.73, 9.33]
  start_heading_deg: 134.7
  goal: [5.73, 2.02]
- id: train-010/013
  start: [1.53, 6.83]
  start_heading_deg: 156.8
  goal: [1.28, 4.17]
- id: train-010/014
  start: [5.38, 8.47]
  start_heading_deg: 24.6
  goal: [5.28, 3.98]
- id: train-010/015
  start: [3.23, 7.78]
  start_heading_deg: -30.5
  goal: [6.03, 1.43]
- id: train-010/016
  start: [7.28, 4.33]
  start_heading_deg: -10.6
  goal: [1.48, 8.08]
- id: train-010/017
  start: [6.43, 3.68]
  start_heading_deg: 133.7
  goal: [3.73, 9.03]
- id: train-010/018
  start: [3.23, 8.83]
  start_heading_deg: -96.6
  goal: [5.62, 7.23]
- id: train-010/019
  start: [3.28, 6.68]
  start_heading_deg: -170.4
  goal: [8.22, 1.18]
- id: train-010/020
  start: [7.03, 8.53]
  start_heading_deg: 176.7
  goal: [1.28, 4.83]
- id: train-010/021
  start: [0.58, 0.48]
  start_heading_deg: -72.1
  goal: [6.08, 8.62]
- id: train-010/022
  start: [2.93, 7.98]
  start_heading_deg: -56.3
  goal: [5.93, 1.28]
- id: train-010/023
  start: [3.48, 2.08]
  start_heading_deg: 77.5
  goal: [7.18, 10.18]
- id: train-010/024
  start: [5.73, 5.93]
  start_heading_deg: 99.5
  goal: [1.62, 6.73]
