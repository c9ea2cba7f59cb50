# generated: askhelp scenarios generate --style val --seed 202 (scene 4)
format: askhelp-scenario/1
name: val-004
split: val
scene:
  size: [16.8, 12.3]
  wall_height: 2.6
  wall_thickness: 0.15
  floor_color: '#7f8c8d'
  wall_color: '#a7b9a5'
  ceiling_color: '#fafafa'
  floor_texture: {kind: tiles, color2: '#5f6969', scale: 1.0}
  wall_texture: {kind: tiles, color2: '#7d8a7b', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [16.8, 0.0]
  - - [9.0, 2.5]
    - [11.25, 2.5]
  - - [12.1, 2.5]
    - [12.92, 2.5]
  - - [12.92, 2.58]
    - [16.8, 2.58]
  - - [9.0, 3.73]
    - [9.38, 3.73]
  - - [10.25, 3.73]
    - [12.92, 3.73]
  - - [0.0, 3.98]
    - [2.01, 3.98]
  - - [2.89, 3.98]
    - [9.0, 3.98]
  - - [0.0, 5.24]
    - [0.69, 5.24]
  - - [1.49, 5.24]
    - [3.79, 5.24]
  - - [4.75, 5.24]
    - [5.6, 5.24]
  - - [6.49, 5.24]
    - [9.0, 5.24]
  - - [9.0, 6.68]
    - [13.22, 6.68]
  - - [14.05, 6.68]
    - [16.8, 6.68]
  - - [0.0, 8.81]
    - [9.0, 8.81]
  - - [9.0, 9.26]
    - [10.02, 9.26]
  - - [10.91, 9.26]
    - [11.82, 9.26]
  - - [11.82, 9.45]
    - [12.36, 9.45]
  - - [13.85, 9.45]
    - [14.35, 9.45]
  - - [14.35, 9.84]
    - [15.08, 9.84]
  - - [15.91, 9.84]
    - [16.8, 9.84]
  - - [0.0, 12.3]
    - [16.8, 12.3]
  - - [0.0, 0.0]
    - [0.0, 12.3]
  - - [2.66, 5.24]
    - [2.66, 6.78]
  - - [2.66, 7.62]
    - [2.66, 8.81]
  - - [3.89, 8.81]
    - [3.89, 9.42]
  - - [3.89, 11.32]
    - [3.89, 12.3]
  - - [4.43, 0.0]
    - [4.43, 1.16]
  - - [4.43, 2.05]
    - [4.43, 3.98]
  - - [5.03, 8.81]
    - [5.03, 9.14]
  - - [5.03, 9.98]
    - [5.03, 12.3]
  - - [5.22, 5.24]
    - [5.22, 8.81]
  - - [5.54, 0.0]
    - [5.54, 1.17]
  - - [5.54, 2.05]
    - [5.54, 3.98]
  - - [9.0, 0.0]
    - [9.0, 5.54]
  - - [9.0, 6.38]
    - [9.0, 7.16]
  - - [9.0, 7.99]
    - [9.0, 10.09]
  - - [9.0, 10.96]
    - [9.0, 12.3]
  - - [11.82, 6.68]
    - [11.82, 7.43]
  - - [11.82, 8.32]
    - [11.82, 12.3]
  - - [12.92, 0.0]
    - [12.92, 0.48]
  - - [12.92, 1.4]
    - [12.92, 6.68]
  - - [14.35, 6.68]
    - [14.35, 10.72]
  - - [14.35, 11.67]
    - [14.35, 12.3]
  - - [16.8, 0.0]
    - [16.8, 12.3]
  obstacles:
  - shape: box
    center: [15.29, 7.64]
    size: [1.14, 0.95, 0.78]
    yaw_deg: 80.1
    color: '#8e44ad'
  - shape: cylinder
    center: [13.18, 10.69]
    radius: 0.21
    height: 0.54
    color: '#c0392b'
  - shape: box
    center: [12.09, 10.31]
    size: [1.0, 0.33, 1.41]
    yaw_deg: 89.6
    color: '#f1c40f'
  - shape: box
    center: [13.5, 7.71]
    size: [0.5, 0.45, 0.87]
    yaw_deg: 178.3
    color: '#34495e'
  - shape: cylinder
    center: [12.48, 7.1]
    radius: 0.21
    height: 0.68
    color: '#34495e'
  - shape: box
    center: [10.31, 10.78]
    size: [0.51, 0.46, 0.86]
    yaw_deg: 51.4
    color: '#f1c40f'
  - shape: cylinder
    center: [10.19, 11.95]
    radius: 0.22
    height: 0.63
    color: '#c0392b'
  - shape: cylinder
    center: [10.72, 7.31]
    radius: 0.21
    height: 0.48
    color: '#16a085'
  - shape: box
    center: [16.31, 3.34]
    size: [0.49, 0.54, 0.95]
    yaw_deg: 54.7
    color: '#2e4a62'
  - shape: box
    center: [14.19, 4.17]
    size: [1.38, 0.74, 0.75]
    yaw_deg: 161.3
    color: '#34495e'
  - shape: cylinder
    center: [15.73, 6.01]
    radius: 0.24
    height: 0.51
    color: '#2e4a62'
  - shape: cylinder
    center: [16.17, 4.58]
    radius: 0.24
    height: 0.57
    color: '#2e4a62'
  - shape: cylinder
    center: [14.03, 1.76]
    radius: 0.17
    height: 0.64
    color: '#16a085'
  - shape: cylinder
    center: [12.18, 5.67]
    radius: 0.17
    height: 0.58
    color: '#34495e'
  - shape: cylinder
    center: [10.65, 4.56]
    radius: 0.24
    height: 0.51
    color: '#c0392b'
  - shape: box
    center: [2.27, 10.73]
    size: [0.5, 0.54, 0.9]
    yaw_deg: 160.4
    color: '#f1c40f'
  - shape: cylinder
    center: [1.94, 11.94]
    radius: 0.19
    height: 0.46
    color: '#ecf0f1'
  - shape: box
    center: [0.28, 10.44]
    size: [0.85, 0.35, 1.29]
    yaw_deg: 87.8
    color: '#f1c40f'
  - shape: box
    center: [5.61, 6.64]
    size: [1.14, 0.56, 0.94]
    yaw_deg: 91.7
    color: '#c0392b'
  - shape: cylinder
    center: [6.71, 6.86]
    radius: 0.23
    height: 0.41
    color: '#27ae60'
  - shape: box
    center: [6.44, 8.49]
    size: [1.17, 0.42, 1.97]
    yaw_deg: 0.0
    color: '#2e4a62'
  - shape: box
    center: [0.77, 6.38]
    size: [0.46, 0.46, 0.87]
    yaw_deg: 115.1
    color: '#16a085'
  - shape: cylinder
    center: [1.67, 1.27]
    radius: 0.26
    height: 0.61
    color: '#8e44ad'
episodes:
- id: val-004/000
  start: [10.88, 10.53]
  start_heading_deg: -44.8
  goal: [6.08, 2.58]
- id: val-004/001
  start: [13.33, 2.18]
  start_heading_deg: 10.4
  goal: [5.78, 9.38]
- id: val-004/002
  start: [7.73, 2.12]
  start_heading_deg: -143.6
  goal: [12.08, 4.88]
- id: val-004/003
  start: [12.58, 2.02]
  start_heading_deg: 74.0
  goal: [10.03, 10.08]
- id: val-004/004
  start: [5.38, 10.73]
  start_heading_deg: 99.8
  goal: [16.23, 7.23]
- id: val-004/005
  start: [8.43, 2.93]
  start_heading_deg: 39.6
  goal: [12.98, 8.58]
- id: val-004/006
  start: [11.03, 8.18]
  start_heading_deg: -90.4
  goal: [11.58, 5.12]
- id: val-004/007
  start: [5.68, 4.48]
  start_heading_deg: -73.0
  goal: [2.73, 0.38]
- id: val-004/008
  start: [6.48, 9.22]
  start_heading_deg: 59.2
  goal: [14.83, 0.98]
- id: val-004/009
  start: [10.43, 7.73]
  start_heading_deg: 20.6
  goal: [2.02, 0.62]
- id: val-004/010
  start: [14.28, 11.23]
  start_heading_deg: -75.4
  goal: [6.18, 2.38]
- id: val-004/011
  start: [6.03, 11.58]
  start_heading_deg: -105.7
  goal: [9.73, 11.93]
- id: val-004/012
  start: [4.23, 4.58]
  start_heading_deg: -112.9
  goal: [15.53, 10.33]
- id: val-004/013
  start: [11.33, 11.38]
  start_heading_deg: 163.0
  goal: [7.88, 11.58]
- id: val-004/014
  start: [3.58, 6.33]
  start_heading_deg: -140.2
  goal: [9.78, 6.12]
- id: val-004/015
  start: [14.93, 9.28]
  start_heading_deg: 16.9
  goal: [12.73, 8.43]
- id: val-004/016
  start: [8.33, 10.08]
  start_heading_deg: 121.3
  goal: [1.53, 2.58]
- id: val-004/017
  start: [8.58, 7.78]
  start_heading_deg: -45.6
  goal: [0.83, 10.93]
- id: val-004/018
  start: [15.68, 4.12]
  start_heading_deg: 123.9
  goal: [0.98, 8.28]
- id: val-004/019
  start: [8.18, 1.98]
  start_heading_deg: -66.7
  goal: [8.08, 10.18]
