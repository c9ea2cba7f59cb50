# generated: askhelp scenarios generate --style val --seed 202 (scene 7)
format: askhelp-scenario/1
name: val-007
split: val
scene:
  size: [17.0, 11.7]
  wall_height: 2.6
  wall_thickness: 0.15
  floor_color: '#9aa5ad'
  wall_color: '#a7b9a5'
  ceiling_color: '#e9eef2'
  floor_texture: {kind: tiles, color2: '#737b81', scale: 1.0}
  wall_texture: {kind: stripes, color2: '#7d8a7b', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [17.0, 0.0]
  - - [6.23, 2.42]
    - [9.33, 2.42]
  - - [0.0, 2.45]
    - [0.31, 2.45]
  - - [3.12, 2.45]
    - [3.6, 2.45]
  - - [3.6, 2.69]
    - [6.23, 2.69]
  - - [9.33, 3.84]
    - [9.87, 3.84]
  - - [10.84, 3.84]
    - [17.0, 3.84]
  - - [6.23, 4.88]
    - [7.48, 4.88]
  - - [8.43, 4.88]
    - [9.33, 4.88]
  - - [0.0, 5.28]
    - [6.23, 5.28]
  - - [9.33, 7.19]
    - [10.03, 7.19]
  - - [11.02, 7.19]
    - [12.29, 7.19]
  - - [12.29, 7.61]
    - [15.18, 7.61]
  - - [16.05, 7.61]
    - [17.0, 7.61]
  - - [6.23, 7.71]
    - [7.55, 7.71]
  - - [8.52, 7.71]
    - [9.33, 7.71]
  - - [3.78, 8.1]
    - [4.91, 8.1]
  - - [5.79, 8.1]
    - [6.23, 8.1]
  - - [9.33, 8.36]
    - [10.28, 8.36]
  - - [11.19, 8.36]
    - [12.29, 8.36]
  - - [0.0, 8.69]
    - [2.43, 8.69]
  - - [12.29, 8.98]
    - [14.07, 8.98]
  - - [14.93, 8.98]
    - [17.0, 8.98]
  - - [0.0, 11.7]
    - [17.0, 11.7]
  - - [0.0, 0.0]
    - [0.0, 11.7]
  - - [2.43, 5.28]
    - [2.43, 7.21]
  - - [2.43, 8.11]
    - [2.43, 9.01]
  - - [2.43, 11.25]
    - [2.43, 11.7]
  - - [3.6, 0.0]
    - [3.6, 0.64]
  - - [3.6, 1.59]
    - [3.6, 3.09]
  - - [3.6, 4.7]
    - [3.6, 5.28]
  - - [3.78, 5.28]
    - [3.78, 6.96]
  - - [3.78, 7.77]
    - [3.78, 9.45]
  - - [3.78, 10.3]
    - [3.78, 11.7]
  - - [6.23, 0.0]
    - [6.23, 3.48]
  - - [6.23, 4.34]
    - [6.23, 6.17]
  - - [6.23, 7.13]
    - [6.23, 9.32]
  - - [6.23, 10.14]
    - [6.23, 11.7]
  - - [9.33, 0.0]
    - [9.33, 0.67]
  - - [9.33, 1.91]
    - [9.33, 9.11]
  - - [9.33, 10.09]
    - [9.33, 11.7]
  - - [12.29, 3.84]
    - [12.29, 5.58]
  - - [12.29, 6.49]
    - [12.29, 11.7]
  - - [12.59, 0.0]
    - [12.59, 1.49]
  - - [12.59, 2.46]
    - [12.59, 3.84]
  - - [13.71, 0.0]
    - [13.71, 0.9]
  - - [13.71, 1.81]
    - [13.71, 3.84]
  - - [17.0, 0.0]
    - [17.0, 11.7]
  obstacles:
  - shape: cylinder
    center: [14.39, 4.58]
    radius: 0.23
    height: 0.8
    color: '#ecf0f1'
  - shape: box
    center: [11.18, 10.51]
    size: [0.49, 0.54, 0.94]
    yaw_deg: 42.6
    color: '#c0392b'
  - shape: box
    center: [10.41, 4.88]
    size: [0.49, 0.54, 0.86]
    yaw_deg: 86.7
    color: '#34495e'
  - shape: box
    center: [11.62, 4.11]
    size: [0.94, 0.33, 1.87]
    yaw_deg: 1.0
    color: '#ecf0f1'
  - shape: box
    center: [15.27, 0.87]
    size: [1.17, 0.74, 0.76]
    yaw_deg: 11.0
    color: '#2e4a62'
  - shape: cylinder
    center: [15.93, 2.1]
    radius: 0.17
    height: 0.62
    color: '#8e44ad'
  - shape: box
    center: [12.2, 3.08]
    size: [0.6, 0.58, 1.34]
    yaw_deg: 92.7
    color: '#27ae60'
  - shape: box
    center: [6.91, 10.9]
    size: [0.53, 0.49, 0.9]
    yaw_deg: 107.5
    color: '#27ae60'
  - shape: cylinder
    center: [7.64, 6.34]
    radius: 0.23
    height: 0.69
    color: '#ecf0f1'
  - shape: box
    center: [8.97, 3.33]
    size: [0.8, 0.5, 1.29]
    yaw_deg: 87.9
    color: '#16a085'
  - shape: box
    center: [6.81, 1.2]
    size: [1.78, 0.94, 0.89]
    yaw_deg: 90.0
    color: '#27ae60'
  - shape: cylinder
    center: [5.67, 11.0]
    radius: 0.29
    height: 0.63
    color: '#2e4a62'
  - shape: cylinder
    center: [4.38, 6.57]
    radius: 0.19
    height: 1.28
    color: '#27ae60'
  - shape: box
    center: [0.62, 9.22]
    size: [0.52, 0.53, 0.99]
    yaw_deg: 149.8
    color: '#16a085'
  - shape: box
    center: [0.83, 10.7]
    size: [1.1, 0.91, 0.76]
    yaw_deg: 17.1
    color: '#ecf0f1'
  - shape: box
    center: [5.05, 5.0]
    size: [1.48, 0.36, 1.51]
    yaw_deg: -1.0
    color: '#34495e'
  - shape: box
    center: [5.05, 1.03]
    size: [1.49, 0.96, 0.73]
    yaw_deg: 61.2
    color: '#27ae60'
  - shape: box
    center: [2.07, 3.55]
    size: [0.5, 0.52, 1.0]
    yaw_deg: 11.6
    color: '#2e4a62'
  - shape: box
    center: [1.87, 4.74]
    size: [0.49, 0.47, 0.93]
    yaw_deg: 96.1
    color: '#c0392b'
episodes:
- id: val-007/000
  start: [13.58, 9.88]
  start_heading_deg: -148.3
  goal: [10.28, 10.08]
- id: val-007/001
  start: [13.28, 8.03]
  start_heading_deg: -110.4
  goal: [7.33, 5.93]
- id: val-007/002
  start: [3.23, 4.53]
  start_heading_deg: -55.1
  goal: [15.53, 7.98]
- id: val-007/003
  start: [2.93, 8.18]
  start_heading_deg: 103.4
  goal: [0.68, 4.17]
- id: val-007/004
  start: [6.93, 5.78]
  start_heading_deg: 119.1
  goal: [2.93, 0.83]
- id: val-007/005
  start: [5.48, 7.53]
  start_heading_deg: -82.0
  goal: [16.53, 1.38]
- id: val-007/006
  start: [14.18, 3.43]
  start_heading_deg: -0.3
  goal: [11.58, 7.68]
- id: val-007/007
  start: [6.08, 3.93]
  start_heading_deg: -156.0
  goal: [4.38, 10.93]
- id: val-007/008
  start: [2.27, 9.58]
  start_heading_deg: -133.2
  goal: [4.62, 2.18]
- id: val-007/009
  start: [1.38, 9.88]
  start_heading_deg: -66.6
  goal: [7.83, 1.12]
- id: val-007/010
  start: [14.03, 9.73]
  start_heading_deg: -172.2
  goal: [7.53, 10.93]
- id: val-007/011
  start: [4.38, 10.23]
  start_heading_deg: 129.6
  goal: [10.28, 5.53]
- id: val-007/012
  start: [15.58, 8.62]
  start_heading_deg: 27.7
  goal: [10.48, 9.38]
- id: val-007/013
  start: [2.88, 10.58]
  start_heading_deg: -17.3
  goal: [14.18, 11.18]
- id: val-007/014
  start: [8.22, 7.98]
  start_heading_deg: -49.6
  goal: [5.28, 3.93]
- id: val-007/015
  start: [1.07, 10.03]
  start_heading_deg: -25.0
  goal: [15.48, 7.28]
- id: val-007/016
  start: [2.18, 4.17]
  start_heading_deg: 103.3
  goal: [2.88, 11.28]
- id: val-007/017
  start: [1.12, 3.93]
  start_heading_deg: 62.3
  goal: [6.73, 9.88]
- id: val-007/018
  start: [13.33, 4.78]
  start_heading_deg: -22.9
  goal: [16.23, 10.03]
- id: val-007/019
  start: [4.17, 7.28]
  start_heading_deg: -151.4
  goal: [9.83, 7.58]
