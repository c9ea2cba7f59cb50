# generated: askhelp scenarios generate --style val --seed 505 (scene 11)
format: askhelp-scenario/1
name: test-011
split: test
scene:
  size: [14.9, 13.0]
  wall_height: 2.6
  wall_thickness: 0.15
  floor_color: '#d2cfc6'
  wall_color: '#8fa6b2'
  ceiling_color: '#fafafa'
  floor_texture: {kind: checker, color2: '#9d9b94', scale: 1.0}
  walls:
  - - [0.0, 0.0]
    - [14.9, 0.0]
  - - [7.88, 2.49]
    - [11.18, 2.49]
  - - [7.88, 3.72]
    - [9.45, 3.72]
  - - [10.38, 3.72]
    - [11.18, 3.72]
  - - [12.29, 4.08]
    - [14.9, 4.08]
  - - [0.0, 4.49]
    - [5.94, 4.49]
  - - [6.84, 4.49]
    - [7.88, 4.49]
  - - [0.0, 6.94]
    - [0.35, 6.94]
  - - [1.31, 6.94]
    - [5.06, 6.94]
  - - [5.87, 6.94]
    - [8.77, 6.94]
  - - [10.79, 6.94]
    - [12.86, 6.94]
  - - [13.77, 6.94]
    - [14.9, 6.94]
  - - [0.0, 9.94]
    - [2.69, 9.94]
  - - [3.65, 9.94]
    - [4.16, 9.94]
  - - [8.41, 9.94]
    - [14.9, 9.94]
  - - [4.16, 10.56]
    - [6.0, 10.56]
  - - [6.91, 10.56]
    - [8.41, 10.56]
  - - [0.0, 13.0]
    - [14.9, 13.0]
  - - [0.0, 0.0]
    - [0.0, 13.0]
  - - [3.86, 0.0]
    - [3.86, 0.5]
  - - [3.86, 1.4]
    - [3.86, 4.49]
  - - [3.97, 4.49]
    - [3.97, 4.96]
  - - [3.97, 5.82]
    - [3.97, 6.94]
  - - [4.16, 6.94]
    - [4.16, 11.72]
  - - [4.16, 12.65]
    - [4.16, 13.0]
  - - [5.13, 0.0]
    - [5.13, 3.16]
  - - [5.13, 4.04]
    - [5.13, 4.49]
  - - [7.88, 0.0]
    - [7.88, 0.48]
  - - [7.88, 1.42]
    - [7.88, 5.24]
  - - [7.88, 6.21]
    - [7.88, 6.94]
  - - [8.41, 6.94]
    - [8.41, 11.26]
  - - [8.41, 12.13]
    - [8.41, 13.0]
  - - [11.18, 0.0]
    - [11.18, 0.81]
  - - [11.18, 1.68]
    - [11.18, 4.72]
  - - [11.18, 5.67]
    - [11.18, 6.94]
  - - [12.29, 0.0]
    - [12.29, 2.38]
  - - [12.29, 3.34]
    - [12.29, 4.41]
  - - [12.29, 6.22]
    - [12.29, 6.94]
  - - [12.43, 6.94]
    - [12.43, 10.34]
  - - [12.43, 11.26]
    - [12.43, 13.0]
  - - [14.9, 0.0]
    - [14.9, 13.0]
  obstacles:
  - shape: box
    center: [13.76, 12.71]
    size: [1.39, 0.38, 1.79]
    yaw_deg: -2.9
    color: '#8e44ad'
  - shape: cylinder
    center: [9.4, 10.27]
    radius: 0.2
    height: 0.59
    color: '#8e44ad'
  - shape: box
    center: [4.5, 9.01]
    size: [0.69, 0.46, 1.33]
    yaw_deg: 91.0
    color: '#2e4a62'
  - shape: box
    center: [6.57, 9.41]
    size: [0.87, 0.65, 0.75]
    yaw_deg: 0.9
    color: '#8e44ad'
  - shape: cylinder
    center: [1.31, 11.05]
    radius: 0.25
    height: 0.69
    color: '#8e44ad'
  - shape: cylinder
    center: [0.41, 9.08]
    radius: 0.24
    height: 0.55
    color: '#ecf0f1'
  - shape: cylinder
    center: [2.87, 8.83]
    radius: 0.2
    height: 0.45
    color: '#16a085'
  - shape: cylinder
    center: [14.11, 5.78]
    radius: 0.23
    height: 0.52
    color: '#16a085'
  - shape: box
    center: [14.24, 4.47]
    size: [0.62, 0.56, 1.39]
    yaw_deg: -2.5
    color: '#8e44ad'
  - shape: cylinder
    center: [12.9, 1.55]
    radius: 0.19
    height: 0.57
    color: '#2e4a62'
  - shape: cylinder
    center: [13.91, 2.6]
    radius: 0.28
    height: 0.79
    color: '#27ae60'
  - shape: box
    center: [9.0, 2.16]
    size: [0.65, 0.46, 1.19]
    yaw_deg: 0.3
    color: '#16a085'
  - shape: box
    center: [10.04, 1.17]
    size: [0.55, 0.47, 0.97]
    yaw_deg: 172.7
    color: '#16a085'
  - shape: cylinder
    center: [9.05, 0.46]
    radius: 0.19
    height: 0.67
    color: '#c0392b'
  - shape: box
    center: [6.5, 1.59]
    size: [0.5, 0.49, 0.92]
    yaw_deg: 64.3
    color: '#ecf0f1'
  - shape: box
    center: [1.95, 3.65]
    size: [0.53, 0.54, 0.95]
    yaw_deg: 150.0
    color: '#ecf0f1'
  - shape: box
    center: [2.05, 2.34]
    size: [0.53, 0.51, 0.98]
    yaw_deg: 46.2
    color: '#8e44ad'
  - shape: box
    center: [0.34, 2.45]
    size: [0.97, 0.47, 1.3]
    yaw_deg: 87.4
    color: '#8e44ad'
episodes:
- id: test-011/000
  start: [1.03, 1.48]
  start_heading_deg: 96.9
  goal: [14.12, 3.73]
- id: test-011/001
  start: [2.23, 8.12]
  start_heading_deg: 71.1
  goal: [4.38, 3.88]
- id: test-011/002
  start: [5.68, 9.68]
  start_heading_deg: -4.2
  goal: [7.93, 9.08]
- id: test-011/003
  start: [14.53, 11.53]
  start_heading_deg: 18.4
  goal: [1.28, 7.68]
- id: test-011/004
  start: [11.98, 0.68]
  start_heading_deg: -51.9
  goal: [2.12, 11.98]
- id: test-011/005
  start: [1.12, 9.62]
  start_heading_deg: 96.7
  goal: [8.47, 6.33]
- id: test-011/006
  start: [10.48, 5.18]
  start_heading_deg: 169.2
  goal: [7.38, 2.68]
- id: test-011/007
  start: [0.93, 2.58]
  start_heading_deg: -174.3
  goal: [7.33, 6.48]
- id: test-011/008
  start: [12.08, 5.08]
  start_heading_deg: 84.8
  goal: [14.12, 11.38]
- id: test-011/009
  start: [1.58, 5.53]
  start_heading_deg: -121.3
  goal: [6.88, 12.28]
- id: test-011/010
  start: [2.33, 3.12]
  start_heading_deg: -86.2
  goal: [2.68, 5.98]
- id: test-011/011
  start: [10.73, 10.58]
  start_heading_deg: 141.2
  goal: [1.23, 7.53]
- id: test-011/012
  start: [4.48, 0.43]
  start_heading_deg: -91.5
  goal: [4.78, 6.43]
- id: test-011/013
  start: [11.78, 12.08]
  start_heading_deg: -167.1
  goal: [8.93, 5.73]
- id: test-011/014
  start: [6.43, 6.43]
  start_heading_deg: 46.7
  goal: [10.33, 8.33]
- id: test-011/015
  start: [11.28, 10.98]
  start_heading_deg: -138.5
  goal: [4.48, 1.83]
- id: test-011/016
  start: [7.48, 2.58]
  start_heading_deg: -108.7
  goal: [9.22, 7.78]
- id: test-011/017
  start: [7.83, 10.93]
  start_heading_deg: 137.9
  goal: [6.28, 3.03]
- id: test-011/018
  start: [2.43, 3.33]
  start_heading_deg: -3.4
  goal: [8.83, 9.58]
- id: test-011/019
  start: [13.12, 8.62]
  start_heading_deg: 11.7
  goal: [9.12, 4.67]
