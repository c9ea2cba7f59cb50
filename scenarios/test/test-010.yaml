# generated: askhelp scenarios generate --style val --seed 505 (scene 10)
format: askhelp-scenario/1
name: test-010
split: test
scene:
  size: [16.6, 9.0]
  wall_height: 2.6
  wall_thickness: 0.15
  floor_color: '#9aa5ad'
  wall_color: '#b7cbbf'
  ceiling_color: '#e9eef2'
  floor_texture: {kind: tiles, color2: '#737b81', scale: 1.0}
  wall_texture: {kind: checker, color2: '#89988f', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [16.6, 0.0]
  - - [0.0, 2.86]
    - [0.32, 2.86]
  - - [1.25, 2.86]
    - [3.19, 2.86]
  - - [9.17, 2.88]
    - [13.06, 2.88]
  - - [13.06, 3.51]
    - [14.69, 3.51]
  - - [15.64, 3.51]
    - [16.6, 3.51]
  - - [3.19, 3.63]
    - [4.52, 3.63]
  - - [5.51, 3.63]
    - [7.17, 3.63]
  - - [8.02, 3.63]
    - [9.17, 3.63]
  - - [3.19, 4.94]
    - [5.16, 4.94]
  - - [5.97, 4.94]
    - [7.12, 4.94]
  - - [8.01, 4.94]
    - [9.17, 4.94]
  - - [0.0, 5.92]
    - [0.9, 5.92]
  - - [1.76, 5.92]
    - [3.19, 5.92]
  - - [9.17, 5.99]
    - [14.7, 5.99]
  - - [15.63, 5.99]
    - [16.6, 5.99]
  - - [0.0, 9.0]
    - [16.6, 9.0]
  - - [0.0, 0.0]
    - [0.0, 9.0]
  - - [3.19, 0.0]
    - [3.19, 7.27]
  - - [3.19, 8.24]
    - [3.19, 9.0]
  - - [6.36, 4.94]
    - [6.36, 9.0]
  - - [6.69, 0.0]
    - [6.69, 3.63]
  - - [9.17, 0.0]
    - [9.17, 7.31]
  - - [9.17, 8.23]
    - [9.17, 9.0]
  - - [13.02, 5.99]
    - [13.02, 6.63]
  - - [13.02, 7.58]
    - [13.02, 9.0]
  - - [13.06, 0.0]
    - [13.06, 1.5]
  - - [13.06, 2.47]
    - [13.06, 3.82]
  - - [13.06, 4.74]
    - [13.06, 5.99]
  - - [16.6, 0.0]
    - [16.6, 9.0]
  obstacles:
  - shape: box
    center: [16.21, 7.27]
    size: [0.99, 0.56, 1.0]
    yaw_deg: 87.7
    color: '#16a085'
  - shape: cylinder
    center: [14.13, 8.71]
    radius: 0.15
    height: 0.45
    color: '#27ae60'
  - shape: cylinder
    center: [13.99, 6.98]
    radius: 0.16
    height: 0.45
    color: '#f1c40f'
  - shape: cylinder
    center: [14.73, 7.92]
    radius: 0.19
    height: 0.6
    color: '#c0392b'
  - shape: box
    center: [10.92, 7.7]
    size: [0.54, 0.45, 0.91]
    yaw_deg: 52.5
    color: '#34495e'
  - shape: cylinder
    center: [14.22, 5.47]
    radius: 0.2
    height: 0.8
    color: '#c0392b'
  - shape: cylinder
    center: [16.09, 2.26]
    radius: 0.21
    height: 0.54
    color: '#f1c40f'
  - shape: box
    center: [16.21, 0.98]
    size: [0.73, 0.56, 1.11]
    yaw_deg: 91.0
    color: '#c0392b'
  - shape: box
    center: [14.27, 0.32]
    size: [0.98, 0.42, 1.93]
    yaw_deg: -0.8
    color: '#2e4a62'
  - shape: cylinder
    center: [11.28, 3.65]
    radius: 0.21
    height: 0.65
    color: '#c0392b'
  - shape: box
    center: [11.13, 5.42]
    size: [1.8, 0.92, 0.86]
    yaw_deg: -0.0
    color: '#2e4a62'
  - shape: box
    center: [11.12, 0.52]
    size: [1.84, 0.82, 0.76]
    yaw_deg: -2.8
    color: '#27ae60'
  - shape: cylinder
    center: [8.61, 5.75]
    radius: 0.22
    height: 1.24
    color: '#8e44ad'
  - shape: box
    center: [8.11, 8.59]
    size: [0.69, 0.6, 1.24]
    yaw_deg: 0.3
    color: '#34495e'
  - shape: box
    center: [4.38, 6.06]
    size: [1.3, 0.76, 0.74]
    yaw_deg: 33.3
    color: '#f1c40f'
  - shape: cylinder
    center: [5.6, 8.27]
    radius: 0.21
    height: 0.7
    color: '#f1c40f'
  - shape: box
    center: [4.06, 1.28]
    size: [1.95, 1.53, 0.63]
    yaw_deg: 91.8
    color: '#c0392b'
  - shape: box
    center: [1.36, 8.46]
    size: [1.6, 0.88, 0.8]
    yaw_deg: 1.7
    color: '#27ae60'
  - shape: cylinder
    center: [1.76, 3.74]
    radius: 0.28
    height: 1.22
    color: '#27ae60'
  - shape: cylinder
    center: [2.66, 4.62]
    radius: 0.27
    height: 0.76
    color: '#34495e'
episodes:
- id: test-010/000
  start: [1.98, 7.12]
  start_heading_deg: 40.5
  goal: [7.33, 4.48]
- id: test-010/001
  start: [14.98, 0.83]
  start_heading_deg: 51.6
  goal: [13.88, 6.33]
- id: test-010/002
  start: [0.98, 3.08]
  start_heading_deg: -152.0
  goal: [7.28, 1.58]
- id: test-010/003
  start: [9.88, 7.48]
  start_heading_deg: -59.9
  goal: [10.48, 3.78]
- id: test-010/004
  start: [5.58, 2.18]
  start_heading_deg: -120.9
  goal: [7.93, 7.93]
- id: test-010/005
  start: [7.18, 3.28]
  start_heading_deg: 67.0
  goal: [2.02, 2.27]
- id: test-010/006
  start: [8.53, 6.88]
  start_heading_deg: -95.9
  goal: [2.12, 2.12]
- id: test-010/007
  start: [7.48, 5.98]
  start_heading_deg: 18.1
  goal: [6.03, 3.12]
- id: test-010/008
  start: [5.58, 0.43]
  start_heading_deg: -4.0
  goal: [7.18, 1.03]
- id: test-010/009
  start: [8.83, 0.62]
  start_heading_deg: 155.0
  goal: [1.93, 5.48]
- id: test-010/010
  start: [0.33, 5.18]
  start_heading_deg: 114.1
  goal: [8.03, 6.33]
- id: test-010/011
  start: [8.22, 6.73]
  start_heading_deg: 55.4
  goal: [3.58, 4.28]
- id: test-010/012
  start: [0.68, 4.83]
  start_heading_deg: 94.3
  goal: [7.93, 7.08]
- id: test-010/013
  start: [7.08, 2.23]
  start_heading_deg: -110.9
  goal: [2.53, 7.58]
- id: test-010/014
  start: [15.18, 6.93]
  start_heading_deg: 141.6
  goal: [7.33, 1.48]
- id: test-010/015
  start: [6.23, 3.08]
  start_heading_deg: 124.4
  goal: [14.53, 4.48]
- id: test-010/016
  start: [0.98, 2.33]
  start_heading_deg: 3.0
  goal: [7.98, 6.28]
- id: test-010/017
  start: [7.03, 6.58]
  start_heading_deg: 158.3
  goal: [5.73, 0.62]
- id: test-010/018
  start: [10.73, 4.17]
  start_heading_deg: -126.3
  goal: [5.48, 7.78]
- id: test-010/019
  start: [11.48, 1.28]
  start_heading_deg: -23.2
  goal: [11.73, 3.68]
