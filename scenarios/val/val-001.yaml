# generated: askhelp scenarios generate --style val --seed 202 (scene 1)
format: askhelp-scenario/1
name: val-001
split: val
scene:
  size: [13.3, 9.7]
  wall_height: 2.6
  wall_thickness: 0.15
  floor_color: '#9aa5ad'
  wall_color: '#8fa6b2'
  ceiling_color: '#e9eef2'
  floor_texture: {kind: tiles, color2: '#737b81', scale: 1.0}
  wall_texture: {kind: tiles, color2: '#6b7c85', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [13.3, 0.0]
  - - [0.0, 2.68]
    - [2.55, 2.68]
  - - [3.82, 2.96]
    - [8.35, 2.96]
  - - [8.35, 4.76]
    - [13.3, 4.76]
  - - [0.0, 5.51]
    - [5.98, 5.51]
  - - [6.97, 5.51]
    - [8.35, 5.51]
  - - [0.0, 9.7]
    - [13.3, 9.7]
  - - [0.0, 0.0]
    - [0.0, 9.7]
  - - [2.55, 0.0]
    - [2.55, 1.07]
  - - [2.55, 1.94]
    - [2.55, 3.89]
  - - [2.55, 4.89]
    - [2.55, 5.51]
  - - [3.82, 0.0]
    - [3.82, 0.74]
  - - [3.82, 1.66]
    - [3.82, 3.75]
  - - [3.82, 4.65]
    - [3.82, 5.51]
  - - [4.02, 5.51]
    - [4.02, 6.12]
  - - [4.02, 7.1]
    - [4.02, 9.7]
  - - [8.35, 0.0]
    - [8.35, 3.31]
  - - [8.35, 4.12]
    - [8.35, 6.61]
  - - [8.35, 7.55]
    - [8.35, 9.7]
  - - [10.77, 4.76]
    - [10.77, 8.15]
  - - [10.77, 9.1]
    - [10.77, 9.7]
  - - [10.84, 0.0]
    - [10.84, 0.9]
  - - [10.84, 1.85]
    - [10.84, 4.76]
  - - [13.3, 0.0]
    - [13.3, 9.7]
  obstacles:
  - shape: box
    center: [12.92, 6.36]
    size: [1.03, 0.55, 1.17]
    yaw_deg: 89.8
    color: '#f1c40f'
  - shape: cylinder
    center: [10.01, 5.78]
    radius: 0.29
    height: 1.08
    color: '#ecf0f1'
  - shape: cylinder
    center: [12.33, 0.63]
    radius: 0.23
    height: 0.65
    color: '#8e44ad'
  - shape: cylinder
    center: [9.98, 3.99]
    radius: 0.23
    height: 0.61
    color: '#2e4a62'
  - shape: cylinder
    center: [8.85, 0.97]
    radius: 0.16
    height: 0.6
    color: '#34495e'
  - shape: cylinder
    center: [5.64, 7.7]
    radius: 0.24
    height: 1.16
    color: '#c0392b'
  - shape: cylinder
    center: [7.16, 8.73]
    radius: 0.16
    height: 0.57
    color: '#34495e'
  - shape: box
    center: [1.89, 9.14]
    size: [1.82, 0.9, 0.81]
    yaw_deg: 2.3
    color: '#16a085'
  - shape: cylinder
    center: [0.31, 5.94]
    radius: 0.2
    height: 0.54
    color: '#ecf0f1'
  - shape: box
    center: [2.11, 5.83]
    size: [1.31, 0.42, 1.45]
    yaw_deg: -0.0
    color: '#8e44ad'
  - shape: box
    center: [2.63, 7.23]
    size: [1.38, 0.79, 0.74]
    yaw_deg: 165.6
    color: '#c0392b'
  - shape: cylinder
    center: [3.25, 2.3]
    radius: 0.18
    height: 0.58
    color: '#2e4a62'
  - shape: cylinder
    center: [4.67, 3.33]
    radius: 0.25
    height: 0.96
    color: '#f1c40f'
  - shape: box
    center: [6.39, 3.95]
    size: [0.84, 0.78, 0.73]
    yaw_deg: 69.9
    color: '#f1c40f'
  - shape: cylinder
    center: [0.74, 4.54]
    radius: 0.22
    height: 0.75
    color: '#16a085'
  - shape: box
    center: [1.23, 3.19]
    size: [2.12, 0.81, 0.83]
    yaw_deg: -2.3
    color: '#c0392b'
episodes:
- id: val-001/000
  start: [0.33, 2.02]
  start_heading_deg: -48.5
  goal: [5.88, 8.38]
- id: val-001/001
  start: [11.23, 8.72]
  start_heading_deg: 84.9
  goal: [10.53, 2.12]
- id: val-001/002
  start: [12.18, 2.53]
  start_heading_deg: 95.3
  goal: [6.48, 0.33]
- id: val-001/003
  start: [11.53, 7.53]
  start_heading_deg: 145.4
  goal: [12.88, 1.48]
- id: val-001/004
  start: [4.33, 4.28]
  start_heading_deg: 66.6
  goal: [12.83, 4.17]
- id: val-001/005
  start: [10.38, 3.58]
  start_heading_deg: 140.6
  goal: [9.68, 6.88]
- id: val-001/006
  start: [9.33, 8.83]
  start_heading_deg: -55.4
  goal: [12.93, 4.08]
- id: val-001/007
  start: [5.83, 3.28]
  start_heading_deg: -79.8
  goal: [7.43, 1.73]
- id: val-001/008
  start: [1.28, 1.98]
  start_heading_deg: 84.5
  goal: [9.03, 2.18]
- id: val-001/009
  start: [12.68, 4.38]
  start_heading_deg: 143.4
  goal: [0.48, 0.68]
- id: val-001/010
  start: [12.62, 3.53]
  start_heading_deg: 36.3
  goal: [9.58, 9.12]
- id: val-001/011
  start: [1.83, 3.83]
  start_heading_deg: -106.6
  goal: [0.38, 1.83]
- id: val-001/012
  start: [10.12, 3.43]
  start_heading_deg: -55.1
  goal: [4.42, 1.23]
- id: val-001/013
  start: [11.18, 7.48]
  start_heading_deg: 88.7
  goal: [9.08, 3.68]
- id: val-001/014
  start: [8.72, 6.73]
  start_heading_deg: -167.7
  goal: [6.12, 1.33]
- id: val-001/015
  start: [4.93, 2.58]
  start_heading_deg: -88.7
  goal: [0.62, 1.78]
- id: val-001/016
  start: [3.28, 3.03]
  start_heading_deg: 86.1
  goal: [4.38, 7.03]
- id: val-001/017
  start: [5.88, 6.93]
  start_heading_deg: -160.5
  goal: [4.33, 4.62]
- id: val-001/018
  start: [12.78, 7.28]
  start_heading_deg: 161.1
  goal: [9.58, 6.28]
- id: val-001/019
  start: [5.83, 0.78]
  start_heading_deg: 16.8
  goal: [8.93, 6.08]
