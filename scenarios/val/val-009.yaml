# generated: askhelp scenarios generate --style val --seed 202 (scene 9)
format: askhelp-scenario/1
name: val-009
split: val
scene:
  size: [16.3, 12.7]
  wall_height: 2.6
  wall_thickness: 0.15
  floor_color: '#c9c9c9'
  wall_color: '#9fb0bd'
  ceiling_color: '#fafafa'
  floor_texture: {kind: tiles, color2: '#969696', scale: 1.0}
  wall_texture: {kind: tiles, color2: '#77848d', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [16.3, 0.0]
  - - [0.0, 2.4]
    - [2.93, 2.4]
  - - [4.05, 3.96]
    - [4.98, 3.96]
  - - [5.8, 3.96]
    - [10.58, 3.96]
  - - [10.58, 4.28]
    - [11.36, 4.28]
  - - [12.17, 4.28]
    - [14.73, 4.28]
  - - [15.69, 4.28]
    - [16.3, 4.28]
  - - [0.0, 5.59]
    - [2.93, 5.59]
  - - [10.58, 5.65]
    - [12.39, 5.65]
  - - [13.2, 5.65]
    - [14.44, 5.65]
  - - [15.33, 5.65]
    - [16.3, 5.65]
  - - [10.58, 8.67]
    - [14.43, 8.67]
  - - [15.42, 8.67]
    - [16.3, 8.67]
  - - [4.05, 8.72]
    - [5.01, 8.72]
  - - [5.82, 8.72]
    - [7.6, 8.72]
  - - [8.57, 8.72]
    - [10.58, 8.72]
  - - [0.0, 8.74]
    - [2.93, 8.74]
  - - [4.05, 10.01]
    - [5.61, 10.01]
  - - [6.54, 10.01]
    - [8.75, 10.01]
  - - [9.67, 10.01]
    - [10.58, 10.01]
  - - [0.0, 12.7]
    - [16.3, 12.7]
  - - [0.0, 0.0]
    - [0.0, 12.7]
  - - [2.93, 0.0]
    - [2.93, 0.69]
  - - [2.93, 1.64]
    - [2.93, 3.59]
  - - [2.93, 4.45]
    - [2.93, 6.02]
  - - [2.93, 6.97]
    - [2.93, 9.16]
  - - [2.93, 11.61]
    - [2.93, 12.7]
  - - [4.05, 0.0]
    - [4.05, 0.4]
  - - [4.05, 1.25]
    - [4.05, 6.15]
  - - [4.05, 7.06]
    - [4.05, 10.37]
  - - [4.05, 11.24]
    - [4.05, 12.7]
  - - [6.7, 3.96]
    - [6.7, 8.72]
  - - [6.82, 0.0]
    - [6.82, 0.7]
  - - [6.82, 1.68]
    - [6.82, 3.96]
  - - [7.23, 10.01]
    - [7.23, 10.75]
  - - [7.23, 11.59]
    - [7.23, 12.7]
  - - [8.09, 0.0]
    - [8.09, 1.11]
  - - [8.09, 2.1]
    - [8.09, 3.96]
  - - [10.58, 0.0]
    - [10.58, 1.02]
  - - [10.58, 1.98]
    - [10.58, 11.22]
  - - [10.58, 12.19]
    - [10.58, 12.7]
  - - [13.58, 0.0]
    - [13.58, 4.28]
  - - [13.58, 8.67]
    - [13.58, 12.7]
  - - [13.83, 5.65]
    - [13.83, 8.67]
  - - [16.3, 0.0]
    - [16.3, 12.7]
  obstacles:
  - shape: cylinder
    center: [3.55, 9.25]
    radius: 0.27
    height: 0.71
    color: '#f1c40f'
  - shape: box
    center: [14.6, 9.83]
    size: [0.49, 0.51, 0.94]
    yaw_deg: 25.7
    color: '#34495e'
  - shape: cylinder
    center: [11.37, 10.99]
    radius: 0.26
    height: 1.25
    color: '#8e44ad'
  - shape: box
    center: [11.94, 9.29]
    size: [1.94, 1.02, 0.64]
    yaw_deg: -0.4
    color: '#8e44ad'
  - shape: cylinder
    center: [15.21, 7.16]
    radius: 0.24
    height: 0.61
    color: '#ecf0f1'
  - shape: box
    center: [14.12, 7.28]
    size: [1.03, 0.36, 1.25]
    yaw_deg: 87.7
    color: '#2e4a62'
  - shape: box
    center: [14.1, 2.13]
    size: [0.53, 0.5, 0.85]
    yaw_deg: 171.0
    color: '#ecf0f1'
  - shape: box
    center: [13.22, 0.88]
    size: [0.73, 0.51, 1.23]
    yaw_deg: 91.9
    color: '#27ae60'
  - shape: cylinder
    center: [13.29, 3.14]
    radius: 0.18
    height: 0.58
    color: '#2e4a62'
  - shape: box
    center: [11.5, 3.04]
    size: [0.54, 0.51, 0.94]
    yaw_deg: 109.5
    color: '#8e44ad'
  - shape: box
    center: [5.75, 11.56]
    size: [1.43, 0.77, 0.74]
    yaw_deg: 172.4
    color: '#ecf0f1'
  - shape: box
    center: [8.04, 4.95]
    size: [1.09, 0.79, 0.73]
    yaw_deg: 16.5
    color: '#27ae60'
  - shape: box
    center: [9.92, 6.98]
    size: [2.05, 1.11, 0.53]
    yaw_deg: 87.2
    color: '#c0392b'
  - shape: box
    center: [5.95, 6.89]
    size: [2.01, 1.29, 0.62]
    yaw_deg: 92.0
    color: '#34495e'
  - shape: box
    center: [9.9, 0.35]
    size: [0.8, 0.5, 1.29]
    yaw_deg: -0.2
    color: '#ecf0f1'
  - shape: cylinder
    center: [9.09, 1.9]
    radius: 0.2
    height: 0.47
    color: '#8e44ad'
  - shape: cylinder
    center: [10.1, 2.99]
    radius: 0.19
    height: 0.72
    color: '#8e44ad'
  - shape: box
    center: [5.64, 1.04]
    size: [0.47, 0.48, 0.96]
    yaw_deg: 47.2
    color: '#2e4a62'
  - shape: cylinder
    center: [6.26, 3.2]
    radius: 0.17
    height: 0.64
    color: '#34495e'
  - shape: box
    center: [1.48, 11.96]
    size: [1.99, 1.27, 0.52]
    yaw_deg: 2.3
    color: '#27ae60'
  - shape: box
    center: [1.28, 6.76]
    size: [0.49, 0.5, 0.99]
    yaw_deg: 160.9
    color: '#f1c40f'
  - shape: cylinder
    center: [0.81, 0.93]
    radius: 0.25
    height: 0.88
    color: '#c0392b'
episodes:
- id: val-009/000
  start: [12.88, 10.53]
  start_heading_deg: -179.9
  goal: [9.38, 2.83]
- id: val-009/001
  start: [1.03, 3.58]
  start_heading_deg: 125.6
  goal: [9.18, 9.68]
- id: val-009/002
  start: [0.48, 7.33]
  start_heading_deg: -166.8
  goal: [9.22, 10.62]
- id: val-009/003
  start: [9.38, 1.07]
  start_heading_deg: -121.2
  goal: [2.38, 7.48]
- id: val-009/004
  start: [14.98, 3.73]
  start_heading_deg: -6.4
  goal: [11.03, 6.28]
- id: val-009/005
  start: [15.88, 10.93]
  start_heading_deg: -105.1
  goal: [6.12, 0.33]
- id: val-009/006
  start: [0.58, 6.73]
  start_heading_deg: -176.8
  goal: [12.83, 5.48]
- id: val-009/007
  start: [1.12, 7.48]
  start_heading_deg: 158.2
  goal: [7.28, 9.68]
- id: val-009/008
  start: [7.43, 6.12]
  start_heading_deg: -124.7
  goal: [0.38, 4.17]
- id: val-009/009
  start: [8.93, 6.78]
  start_heading_deg: -168.1
  goal: [0.88, 7.73]
- id: val-009/010
  start: [15.23, 11.43]
  start_heading_deg: -153.8
  goal: [8.83, 0.58]
- id: val-009/011
  start: [13.08, 2.33]
  start_heading_deg: -85.2
  goal: [13.58, 4.98]
- id: val-009/012
  start: [12.12, 0.58]
  start_heading_deg: -123.1
  goal: [15.48, 2.73]
- id: val-009/013
  start: [8.68, 3.03]
  start_heading_deg: -111.8
  goal: [0.43, 10.62]
- id: val-009/014
  start: [5.73, 4.33]
  start_heading_deg: 78.0
  goal: [7.78, 1.53]
- id: val-009/015
  start: [0.73, 1.78]
  start_heading_deg: 27.7
  goal: [15.12, 4.67]
- id: val-009/016
  start: [1.43, 3.03]
  start_heading_deg: 29.0
  goal: [12.03, 8.03]
- id: val-009/017
  start: [11.53, 2.08]
  start_heading_deg: -43.6
  goal: [14.12, 11.93]
- id: val-009/018
  start: [8.03, 10.83]
  start_heading_deg: 68.8
  goal: [9.78, 1.03]
- id: val-009/019
  start: [0.68, 7.58]
  start_heading_deg: 10.5
  goal: [3.53, 3.98]
