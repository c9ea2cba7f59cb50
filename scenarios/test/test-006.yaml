# generated: askhelp scenarios generate --style val --seed 505 (scene 6)
format: askhelp-scenario/1
name: test-006
split: test
scene:
  size: [14.0, 12.5]
  wall_height: 2.6
  wall_thickness: 0.15
  floor_color: '#9aa5ad'
  wall_color: '#b7cbbf'
  ceiling_color: '#fafafa'
  floor_texture: {kind: tiles, color2: '#737b81', scale: 1.0}
  wall_texture: {kind: stripes, color2: '#89988f', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [14.0, 0.0]
  - - [5.95, 4.1]
    - [6.8, 4.1]
  - - [7.65, 4.1]
    - [8.77, 4.1]
  - - [9.72, 4.1]
    - [14.0, 4.1]
  - - [0.0, 4.5]
    - [0.92, 4.5]
  - - [1.82, 4.5]
    - [5.95, 4.5]
  - - [0.0, 8.5]
    - [0.9, 8.5]
  - - [1.8, 8.5]
    - [4.23, 8.5]
  - - [5.09, 8.5]
    - [6.45, 8.5]
  - - [7.44, 8.5]
    - [9.29, 8.5]
  - - [10.13, 8.5]
    - [11.85, 8.5]
  - - [12.74, 8.5]
    - [14.0, 8.5]
  - - [0.0, 9.65]
    - [1.7, 9.65]
  - - [2.67, 9.65]
    - [10.07, 9.65]
  - - [10.97, 9.65]
    - [12.38, 9.65]
  - - [13.27, 9.65]
    - [14.0, 9.65]
  - - [0.0, 12.5]
    - [14.0, 12.5]
  - - [0.0, 0.0]
    - [0.0, 12.5]
  - - [2.41, 0.0]
    - [2.41, 4.5]
  - - [3.01, 4.5]
    - [3.01, 8.5]
  - - [3.53, 9.65]
    - [3.53, 12.5]
  - - [5.95, 0.0]
    - [5.95, 2.56]
  - - [5.95, 3.54]
    - [5.95, 8.5]
  - - [7.69, 9.65]
    - [7.69, 10.83]
  - - [7.69, 11.74]
    - [7.69, 12.5]
  - - [8.36, 4.1]
    - [8.36, 8.5]
  - - [9.08, 9.65]
    - [9.08, 10.71]
  - - [9.08, 11.59]
    - [9.08, 12.5]
  - - [10.08, 0.0]
    - [10.08, 1.83]
  - - [10.08, 2.74]
    - [10.08, 4.1]
  - - [10.83, 4.1]
    - [10.83, 8.5]
  - - [11.57, 9.65]
    - [11.57, 12.5]
  - - [14.0, 0.0]
    - [14.0, 12.5]
  obstacles:
  - shape: cylinder
    center: [12.96, 11.8]
    radius: 0.21
    height: 0.93
    color: '#c0392b'
  - shape: cylinder
    center: [12.39, 11.1]
    radius: 0.15
    height: 1.16
    color: '#27ae60'
  - shape: cylinder
    center: [13.53, 10.81]
    radius: 0.22
    height: 0.55
    color: '#f1c40f'
  - shape: cylinder
    center: [10.14, 10.72]
    radius: 0.22
    height: 0.59
    color: '#c0392b'
  - shape: cylinder
    center: [11.27, 10.92]
    radius: 0.16
    height: 0.78
    color: '#34495e'
  - shape: cylinder
    center: [11.14, 11.94]
    radius: 0.25
    height: 1.17
    color: '#16a085'
  - shape: box
    center: [6.04, 10.01]
    size: [1.08, 0.5, 1.0]
    yaw_deg: 2.6
    color: '#34495e'
  - shape: box
    center: [4.65, 12.03]
    size: [0.51, 0.48, 0.99]
    yaw_deg: 170.7
    color: '#ecf0f1'
  - shape: cylinder
    center: [4.73, 10.78]
    radius: 0.19
    height: 0.41
    color: '#34495e'
  - shape: cylinder
    center: [6.65, 11.36]
    radius: 0.23
    height: 0.55
    color: '#16a085'
  - shape: box
    center: [3.8, 10.41]
    size: [0.87, 0.33, 1.44]
    yaw_deg: 87.8
    color: '#ecf0f1'
  - shape: box
    center: [2.63, 12.03]
    size: [0.48, 0.47, 0.99]
    yaw_deg: 96.3
    color: '#16a085'
  - shape: cylinder
    center: [0.76, 10.68]
    radius: 0.2
    height: 0.62
    color: '#16a085'
  - shape: box
    center: [1.95, 10.97]
    size: [0.49, 0.48, 0.93]
    yaw_deg: 159.3
    color: '#8e44ad'
  - shape: box
    center: [11.21, 4.96]
    size: [0.81, 0.56, 1.08]
    yaw_deg: 90.5
    color: '#8e44ad'
  - shape: cylinder
    center: [8.92, 6.05]
    radius: 0.18
    height: 0.62
    color: '#ecf0f1'
  - shape: cylinder
    center: [10.06, 6.08]
    radius: 0.17
    height: 0.63
    color: '#f1c40f'
  - shape: cylinder
    center: [6.48, 6.5]
    radius: 0.25
    height: 0.94
    color: '#8e44ad'
  - shape: box
    center: [7.67, 7.58]
    size: [0.45, 0.48, 0.92]
    yaw_deg: 70.2
    color: '#2e4a62'
  - shape: box
    center: [13.73, 3.21]
    size: [1.15, 0.33, 1.96]
    yaw_deg: 90.1
    color: '#2e4a62'
  - shape: cylinder
    center: [10.71, 3.54]
    radius: 0.21
    height: 0.63
    color: '#2e4a62'
  - shape: box
    center: [13.31, 0.3]
    size: [1.11, 0.4, 1.66]
    yaw_deg: -1.2
    color: '#ecf0f1'
  - shape: cylinder
    center: [11.88, 1.93]
    radius: 0.26
    height: 1.2
    color: '#f1c40f'
  - shape: cylinder
    center: [11.91, 3.36]
    radius: 0.18
    height: 0.62
    color: '#c0392b'
  - shape: box
    center: [8.36, 0.27]
    size: [0.87, 0.32, 1.29]
    yaw_deg: -1.0
    color: '#27ae60'
  - shape: box
    center: [6.22, 1.77]
    size: [0.85, 0.32, 1.97]
    yaw_deg: 87.1
    color: '#8e44ad'
  - shape: cylinder
    center: [7.55, 2.74]
    radius: 0.3
    height: 0.6
    color: '#f1c40f'
  - shape: box
    center: [4.6, 5.99]
    size: [1.2, 0.69, 0.73]
    yaw_deg: 130.8
    color: '#34495e'
  - shape: cylinder
    center: [3.55, 5.14]
    radius: 0.16
    height: 0.6
    color: '#c0392b'
  - shape: cylinder
    center: [1.91, 6.24]
    radius: 0.21
    height: 0.47
    color: '#16a085'
  - shape: cylinder
    center: [3.48, 2.9]
    radius: 0.28
    height: 0.99
    color: '#ecf0f1'
  - shape: cylinder
    center: [3.86, 0.98]
    radius: 0.17
    height: 0.69
    color: '#8e44ad'
  - shape: cylinder
    center: [5.02, 1.59]
    radius: 0.22
    height: 0.87
    color: '#f1c40f'
  - shape: box
    center: [5.21, 0.3]
    size: [1.09, 0.39, 1.83]
    yaw_deg: 2.3
    color: '#f1c40f'
  - shape: cylinder
    center: [4.61, 3.34]
    radius: 0.18
    height: 0.98
    color: '#16a085'
  - shape: box
    center: [3.13, 4.14]
    size: [1.12, 0.5, 1.37]
    yaw_deg: -1.4
    color: '#2e4a62'
  - shape: cylinder
    center: [1.15, 1.6]
    radius: 0.28
    height: 0.77
    color: '#34495e'
  - shape: cylinder
    center: [0.27, 1.05]
    radius: 0.15
    height: 0.47
    color: '#c0392b'
episodes:
- id: test-006/000
  start: [9.47, 0.88]
  start_heading_deg: -54.7
  goal: [12.38, 8.72]
- id: test-006/001
  start: [9.62, 1.38]
  start_heading_deg: -30.2
  goal: [3.88, 4.88]
- id: test-006/002
  start: [9.47, 11.62]
  start_heading_deg: 163.7
  goal: [2.78, 3.18]
- id: test-006/003
  start: [3.78, 7.38]
  start_heading_deg: -87.1
  goal: [12.08, 4.78]
- id: test-006/004
  start: [12.18, 8.08]
  start_heading_deg: -97.4
  goal: [8.47, 9.28]
- id: test-006/005
  start: [12.68, 4.62]
  start_heading_deg: -130.7
  goal: [8.28, 1.18]
- id: test-006/006
  start: [3.98, 2.23]
  start_heading_deg: 12.2
  goal: [4.53, 10.38]
- id: test-006/007
  start: [2.88, 2.12]
  start_heading_deg: -137.3
  goal: [7.28, 5.62]
- id: test-006/008
  start: [2.48, 11.33]
  start_heading_deg: -136.6
  goal: [12.68, 6.43]
- id: test-006/009
  start: [3.53, 7.08]
  start_heading_deg: -151.0
  goal: [2.73, 0.48]
- id: test-006/010
  start: [4.58, 11.23]
  start_heading_deg: 132.2
  goal: [2.12, 9.28]
- id: test-006/011
  start: [3.68, 8.93]
  start_heading_deg: -13.0
  goal: [7.18, 5.08]
- id: test-006/012
  start: [4.08, 8.03]
  start_heading_deg: -67.9
  goal: [7.38, 6.18]
- id: test-006/013
  start: [9.18, 1.28]
  start_heading_deg: 130.9
  goal: [5.58, 1.28]
- id: test-006/014
  start: [12.98, 5.33]
  start_heading_deg: -59.6
  goal: [9.12, 7.43]
- id: test-006/015
  start: [1.88, 8.18]
  start_heading_deg: 19.5
  goal: [7.28, 4.48]
- id: test-006/016
  start: [4.62, 7.28]
  start_heading_deg: 60.3
  goal: [11.98, 0.48]
- id: test-006/017
  start: [5.08, 11.53]
  start_heading_deg: -19.0
  goal: [10.23, 5.08]
- id: test-006/018
  start: [10.08, 5.38]
  start_heading_deg: -115.3
  goal: [12.78, 2.43]
- id: test-006/019
  start: [11.48, 3.38]
  start_heading_deg: -10.7
  goal: [7.58, 3.78]
