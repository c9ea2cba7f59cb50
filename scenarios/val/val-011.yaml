# generated: askhelp scenarios generate --style val --seed 202 (scene 11)
format: askhelp-scenario/1
name: val-011
split: val
scene:
  size: [15.0, 10.4]
  wall_height: 2.6
  wall_thickness: 0.15
  floor_color: '#d2cfc6'
  wall_color: '#9fb0bd'
  ceiling_color: '#e9eef2'
  floor_texture: {kind: tiles, color2: '#9d9b94', scale: 1.0}
  wall_texture: {kind: checker, color2: '#77848d', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [15.0, 0.0]
  - - [0.0, 2.46]
    - [3.78, 2.46]
  - - [5.18, 2.53]
    - [7.99, 2.53]
  - - [7.99, 2.58]
    - [8.92, 2.58]
  - - [9.88, 2.58]
    - [13.54, 2.58]
  - - [14.54, 2.58]
    - [15.0, 2.58]
  - - [0.0, 4.91]
    - [1.11, 4.91]
  - - [2.11, 4.91]
    - [3.78, 4.91]
  - - [5.18, 5.02]
    - [7.99, 5.02]
  - - [10.69, 5.08]
    - [15.0, 5.08]
  - - [7.99, 5.16]
    - [9.31, 5.16]
  - - [10.14, 5.16]
    - [10.69, 5.16]
  - - [0.0, 6.09]
    - [1.33, 6.09]
  - - [2.27, 6.09]
    - [3.78, 6.09]
  - - [7.99, 7.71]
    - [8.66, 7.71]
  - - [9.54, 7.71]
    - [13.07, 7.71]
  - - [14.04, 7.71]
    - [15.0, 7.71]
  - - [5.18, 7.94]
    - [7.99, 7.94]
  - - [0.0, 10.4]
    - [15.0, 10.4]
  - - [0.0, 0.0]
    - [0.0, 10.4]
  - - [3.78, 0.0]
    - [3.78, 1.3]
  - - [3.78, 2.12]
    - [3.78, 2.95]
  - - [3.78, 3.89]
    - [3.78, 9.1]
  - - [3.78, 10.06]
    - [3.78, 10.4]
  - - [5.18, 0.0]
    - [5.18, 1.18]
  - - [5.18, 2.01]
    - [5.18, 3.62]
  - - [5.18, 4.48]
    - [5.18, 5.42]
  - - [5.18, 7.52]
    - [5.18, 8.25]
  - - [5.18, 9.16]
    - [5.18, 10.4]
  - - [7.99, 0.0]
    - [7.99, 3.73]
  - - [7.99, 4.58]
    - [7.99, 10.4]
  - - [10.69, 2.58]
    - [10.69, 3.38]
  - - [10.69, 4.3]
    - [10.69, 5.9]
  - - [10.69, 6.75]
    - [10.69, 7.71]
  - - [11.43, 7.71]
    - [11.43, 8.21]
  - - [11.43, 10.06]
    - [11.43, 10.4]
  - - [12.54, 7.71]
    - [12.54, 8.3]
  - - [12.54, 9.21]
    - [12.54, 10.4]
  - - [12.57, 0.0]
    - [12.57, 2.58]
  - - [15.0, 0.0]
    - [15.0, 10.4]
  obstacles:
  - shape: cylinder
    center: [4.37, 5.28]
    radius: 0.25
    height: 0.44
    color: '#27ae60'
  - shape: box
    center: [13.69, 9.56]
    size: [0.83, 0.93, 0.78]
    yaw_deg: 178.6
    color: '#f1c40f'
  - shape: cylinder
    center: [14.49, 8.24]
    radius: 0.21
    height: 0.56
    color: '#ecf0f1'
  - shape: box
    center: [10.53, 8.07]
    size: [1.03, 0.5, 1.29]
    yaw_deg: 0.6
    color: '#f1c40f'
  - shape: box
    center: [12.88, 5.67]
    size: [0.47, 0.54, 0.86]
    yaw_deg: 95.8
    color: '#f1c40f'
  - shape: cylinder
    center: [11.58, 7.3]
    radius: 0.18
    height: 0.53
    color: '#8e44ad'
  - shape: box
    center: [14.46, 6.1]
    size: [0.47, 0.53, 1.0]
    yaw_deg: 26.6
    color: '#27ae60'
  - shape: box
    center: [13.97, 3.87]
    size: [0.5, 0.47, 0.89]
    yaw_deg: 177.7
    color: '#ecf0f1'
  - shape: cylinder
    center: [12.89, 4.52]
    radius: 0.18
    height: 0.5
    color: '#27ae60'
  - shape: box
    center: [8.3, 6.55]
    size: [0.8, 0.41, 1.4]
    yaw_deg: 90.0
    color: '#34495e'
  - shape: cylinder
    center: [8.73, 3.33]
    radius: 0.19
    height: 0.9
    color: '#c0392b'
  - shape: cylinder
    center: [11.7, 1.13]
    radius: 0.16
    height: 0.57
    color: '#2e4a62'
  - shape: box
    center: [11.3, 2.28]
    size: [1.71, 0.39, 1.62]
    yaw_deg: 0.6
    color: '#ecf0f1'
  - shape: box
    center: [9.16, 0.28]
    size: [1.4, 0.34, 1.69]
    yaw_deg: 1.8
    color: '#27ae60'
  - shape: box
    center: [7.2, 9.23]
    size: [1.96, 1.37, 0.56]
    yaw_deg: 90.6
    color: '#27ae60'
  - shape: cylinder
    center: [7.07, 6.37]
    radius: 0.17
    height: 0.64
    color: '#27ae60'
  - shape: cylinder
    center: [6.81, 2.06]
    radius: 0.26
    height: 0.56
    color: '#16a085'
  - shape: box
    center: [7.58, 0.92]
    size: [0.75, 0.6, 0.98]
    yaw_deg: 89.8
    color: '#16a085'
  - shape: box
    center: [6.08, 0.34]
    size: [1.16, 0.46, 1.28]
    yaw_deg: -2.5
    color: '#27ae60'
  - shape: box
    center: [1.4, 10.13]
    size: [0.85, 0.33, 1.37]
    yaw_deg: -2.8
    color: '#8e44ad'
  - shape: cylinder
    center: [1.58, 8.61]
    radius: 0.3
    height: 0.9
    color: '#16a085'
  - shape: box
    center: [2.52, 7.98]
    size: [0.47, 0.55, 0.9]
    yaw_deg: 172.1
    color: '#c0392b'
  - shape: box
    center: [1.2, 1.2]
    size: [1.31, 0.68, 0.77]
    yaw_deg: 104.6
    color: '#ecf0f1'
episodes:
- id: val-011/000
  start: [8.43, 5.88]
  start_heading_deg: 41.6
  goal: [3.28, 5.53]
- id: val-011/001
  start: [2.38, 10.08]
  start_heading_deg: 145.5
  goal: [12.48, 6.98]
- id: val-011/002
  start: [5.88, 3.48]
  start_heading_deg: -121.4
  goal: [3.48, 3.08]
- id: val-011/003
  start: [0.43, 7.33]
  start_heading_deg: 23.9
  goal: [10.08, 5.78]
- id: val-011/004
  start: [4.58, 1.23]
  start_heading_deg: -158.8
  goal: [14.43, 1.68]
- id: val-011/005
  start: [2.83, 1.78]
  start_heading_deg: -89.3
  goal: [9.58, 2.48]
- id: val-011/006
  start: [4.38, 3.93]
  start_heading_deg: 92.3
  goal: [11.68, 0.33]
- id: val-011/007
  start: [4.38, 8.22]
  start_heading_deg: -162.5
  goal: [12.93, 3.88]
- id: val-011/008
  start: [1.53, 3.93]
  start_heading_deg: 179.4
  goal: [11.28, 9.28]
- id: val-011/009
  start: [5.93, 1.88]
  start_heading_deg: 28.0
  goal: [8.38, 3.98]
- id: val-011/010
  start: [5.98, 6.68]
  start_heading_deg: 177.4
  goal: [12.23, 8.93]
- id: val-011/011
  start: [13.88, 2.62]
  start_heading_deg: -178.9
  goal: [4.73, 1.83]
- id: val-011/012
  start: [9.53, 6.08]
  start_heading_deg: 72.3
  goal: [1.07, 7.18]
- id: val-011/013
  start: [1.12, 5.78]
  start_heading_deg: -34.2
  goal: [6.08, 9.53]
- id: val-011/014
  start: [9.18, 3.83]
  start_heading_deg: 59.5
  goal: [6.58, 6.12]
- id: val-011/015
  start: [3.62, 9.73]
  start_heading_deg: 91.9
  goal: [9.88, 7.12]
- id: val-011/016
  start: [11.33, 4.08]
  start_heading_deg: 35.6
  goal: [9.93, 9.18]
- id: val-011/017
  start: [13.03, 1.78]
  start_heading_deg: -90.0
  goal: [0.83, 3.98]
- id: val-011/018
  start: [4.12, 5.88]
  start_heading_deg: 84.0
  goal: [1.43, 3.48]
- id: val-011/019
  start: [9.18, 6.48]
  start_heading_deg: 175.3
  goal: [2.88, 6.53]
