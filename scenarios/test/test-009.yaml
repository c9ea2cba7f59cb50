# generated: askhelp scenarios generate --style val --seed 505 (scene 9)
format: askhelp-scenario/1
name: test-009
split: test
scene:
  size: [14.0, 11.8]
  wall_height: 2.6
  wall_thickness: 0.15
  floor_color: '#7f8c8d'
  wall_color: '#c4ccd6'
  ceiling_color: '#e9eef2'
  floor_texture: {kind: tiles, color2: '#5f6969', scale: 1.0}
  wall_texture: {kind: tiles, color2: '#9399a0', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [14.0, 0.0]
  - - [5.78, 2.71]
    - [14.0, 2.71]
  - - [0.0, 3.2]
    - [0.55, 3.2]
  - - [1.37, 3.2]
    - [4.55, 3.2]
  - - [0.0, 4.36]
    - [1.06, 4.36]
  - - [2.02, 4.36]
    - [4.55, 4.36]
  - - [5.78, 7.1]
    - [6.27, 7.1]
  - - [8.4, 7.1]
    - [12.65, 7.1]
  - - [13.46, 7.1]
    - [14.0, 7.1]
  - - [0.0, 8.2]
    - [4.55, 8.2]
  - - [0.0, 11.8]
    - [14.0, 11.8]
  - - [0.0, 0.0]
    - [0.0, 11.8]
  - - [4.55, 0.0]
    - [4.55, 6.64]
  - - [4.55, 7.47]
    - [4.55, 8.96]
  - - [4.55, 9.87]
    - [4.55, 11.8]
  - - [5.78, 0.0]
    - [5.78, 0.93]
  - - [5.78, 1.92]
    - [5.78, 5.84]
  - - [5.78, 6.76]
    - [5.78, 8.14]
  - - [5.78, 8.98]
    - [5.78, 11.8]
  - - [8.72, 7.1]
    - [8.72, 11.8]
  - - [8.77, 0.0]
    - [8.77, 1.42]
  - - [8.77, 2.24]
    - [8.77, 2.71]
  - - [9.85, 2.71]
    - [9.85, 5.56]
  - - [9.85, 6.55]
    - [9.85, 7.1]
  - - [10.13, 0.0]
    - [10.13, 1.22]
  - - [10.13, 2.08]
    - [10.13, 2.71]
  - - [11.24, 7.1]
    - [11.24, 9.26]
  - - [11.24, 10.15]
    - [11.24, 11.8]
  - - [14.0, 0.0]
    - [14.0, 11.8]
  obstacles:
  - shape: cylinder
    center: [5.07, 4.21]
    radius: 0.19
    height: 0.7
    color: '#ecf0f1'
  - shape: cylinder
    center: [11.62, 8.47]
    radius: 0.27
    height: 1.13
    color: '#8e44ad'
  - shape: box
    center: [13.65, 10.44]
    size: [0.97, 0.48, 1.01]
    yaw_deg: 87.7
    color: '#16a085'
  - shape: cylinder
    center: [11.75, 10.75]
    radius: 0.28
    height: 0.85
    color: '#f1c40f'
  - shape: cylinder
    center: [10.64, 10.62]
    radius: 0.18
    height: 1.03
    color: '#8e44ad'
  - shape: box
    center: [9.98, 7.63]
    size: [1.72, 0.86, 0.81]
    yaw_deg: 1.7
    color: '#27ae60'
  - shape: box
    center: [9.74, 11.53]
    size: [0.95, 0.33, 1.64]
    yaw_deg: 1.7
    color: '#27ae60'
  - shape: box
    center: [7.32, 10.34]
    size: [0.46, 0.53, 0.87]
    yaw_deg: 103.2
    color: '#ecf0f1'
  - shape: box
    center: [6.83, 11.51]
    size: [1.72, 0.37, 1.85]
    yaw_deg: 1.5
    color: '#34495e'
  - shape: cylinder
    center: [10.19, 4.11]
    radius: 0.16
    height: 1.02
    color: '#16a085'
  - shape: cylinder
    center: [13.51, 5.43]
    radius: 0.29
    height: 0.75
    color: '#16a085'
  - shape: cylinder
    center: [11.58, 3.7]
    radius: 0.3
    height: 1.03
    color: '#34495e'
  - shape: cylinder
    center: [12.27, 5.06]
    radius: 0.18
    height: 0.79
    color: '#34495e'
  - shape: cylinder
    center: [13.4, 3.72]
    radius: 0.2
    height: 0.98
    color: '#f1c40f'
  - shape: box
    center: [8.35, 2.98]
    size: [1.02, 0.32, 1.29]
    yaw_deg: -2.1
    color: '#f1c40f'
  - shape: box
    center: [7.35, 5.78]
    size: [1.46, 0.82, 0.74]
    yaw_deg: 163.6
    color: '#c0392b'
  - shape: cylinder
    center: [8.58, 4.65]
    radius: 0.24
    height: 0.46
    color: '#34495e'
  - shape: box
    center: [12.25, 1.25]
    size: [1.14, 0.66, 0.76]
    yaw_deg: 70.4
    color: '#34495e'
  - shape: cylinder
    center: [13.55, 1.79]
    radius: 0.16
    height: 0.53
    color: '#34495e'
  - shape: box
    center: [0.51, 9.8]
    size: [1.92, 0.81, 0.87]
    yaw_deg: 87.1
    color: '#c0392b'
  - shape: box
    center: [2.3, 11.54]
    size: [1.35, 0.31, 1.55]
    yaw_deg: 2.3
    color: '#27ae60'
  - shape: box
    center: [2.58, 4.96]
    size: [0.53, 0.46, 0.98]
    yaw_deg: 173.6
    color: '#2e4a62'
  - shape: box
    center: [1.12, 6.32]
    size: [1.51, 0.76, 0.78]
    yaw_deg: 17.3
    color: '#27ae60'
  - shape: box
    center: [0.69, 7.94]
    size: [1.1, 0.3, 1.35]
    yaw_deg: 2.8
    color: '#27ae60'
  - shape: box
    center: [3.27, 7.44]
    size: [0.51, 0.48, 0.95]
    yaw_deg: 22.2
    color: '#27ae60'
  - shape: box
    center: [0.64, 1.24]
    size: [1.94, 1.06, 0.55]
    yaw_deg: 91.8
    color: '#16a085'
  - shape: cylinder
    center: [2.05, 2.26]
    radius: 0.2
    height: 0.43
    color: '#16a085'
  - shape: cylinder
    center: [2.76, 1.12]
    radius: 0.21
    height: 0.66
    color: '#c0392b'
  - shape: cylinder
    center: [3.49, 1.92]
    radius: 0.28
    height: 0.82
    color: '#ecf0f1'
episodes:
- id: test-009/000
  start: [13.38, 6.38]
  start_heading_deg: -175.1
  goal: [1.43, 1.07]
- id: test-009/001
  start: [6.12, 1.07]
  start_heading_deg: -99.8
  goal: [1.12, 7.43]
- id: test-009/002
  start: [4.88, 6.03]
  start_heading_deg: -117.2
  goal: [10.83, 9.03]
- id: test-009/003
  start: [9.22, 9.53]
  start_heading_deg: 97.4
  goal: [10.18, 4.67]
- id: test-009/004
  start: [3.58, 11.28]
  start_heading_deg: 159.1
  goal: [9.22, 0.88]
- id: test-009/005
  start: [7.43, 1.03]
  start_heading_deg: 169.5
  goal: [12.62, 4.62]
- id: test-009/006
  start: [2.93, 5.78]
  start_heading_deg: 170.9
  goal: [9.53, 9.73]
- id: test-009/007
  start: [3.78, 5.08]
  start_heading_deg: -79.8
  goal: [4.17, 3.83]
- id: test-009/008
  start: [2.02, 11.12]
  start_heading_deg: -6.2
  goal: [2.83, 2.88]
- id: test-009/009
  start: [2.27, 1.33]
  start_heading_deg: -112.9
  goal: [9.28, 1.48]
- id: test-009/010
  start: [0.43, 3.73]
  start_heading_deg: -7.0
  goal: [2.78, 10.38]
- id: test-009/011
  start: [7.08, 7.08]
  start_heading_deg: -143.1
  goal: [1.93, 5.08]
- id: test-009/012
  start: [7.68, 2.12]
  start_heading_deg: -144.4
  goal: [8.38, 3.48]
- id: test-009/013
  start: [7.78, 10.78]
  start_heading_deg: 45.9
  goal: [13.33, 8.03]
- id: test-009/014
  start: [12.78, 4.78]
  start_heading_deg: 13.2
  goal: [7.78, 1.88]
- id: test-009/015
  start: [6.38, 4.78]
  start_heading_deg: 179.8
  goal: [9.33, 9.03]
- id: test-009/016
  start: [3.93, 2.23]
  start_heading_deg: -8.6
  goal: [3.93, 9.33]
- id: test-009/017
  start: [5.33, 5.48]
  start_heading_deg: -104.1
  goal: [6.23, 8.62]
- id: test-009/018
  start: [5.78, 1.53]
  start_heading_deg: 114.2
  goal: [12.18, 8.88]
- id: test-009/019
  start: [13.68, 11.43]
  start_heading_deg: 81.6
  goal: [3.43, 10.53]
