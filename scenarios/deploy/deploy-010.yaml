# generated: askhelp scenarios generate --style val --seed 404 (scene 10)
format: askhelp-scenario/1
name: deploy-010
split: deploy
scene:
  size: [15.2, 12.9]
  wall_height: 2.6
  wall_thickness: 0.15
  floor_color: '#d2cfc6'
  wall_color: '#a7b9a5'
  ceiling_color: '#e9eef2'
  floor_texture: {kind: tiles, color2: '#9d9b94', scale: 1.0}
  wall_texture: {kind: stripes, color2: '#7d8a7b', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [15.2, 0.0]
  - - [12.39, 2.76]
    - [13.87, 2.76]
  - - [14.82, 2.76]
    - [15.2, 2.76]
  - - [8.33, 2.78]
    - [9.1, 2.78]
  - - [9.91, 2.78]
    - [12.39, 2.78]
  - - [0.0, 2.99]
    - [1.01, 2.99]
  - - [1.97, 2.99]
    - [6.43, 2.99]
  - - [7.25, 2.99]
    - [8.33, 2.99]
  - - [8.33, 4.06]
    - [9.67, 4.06]
  - - [10.55, 4.06]
    - [12.39, 4.06]
  - - [12.39, 5.42]
    - [15.2, 5.42]
  - - [0.0, 7.18]
    - [0.88, 7.18]
  - - [1.86, 7.18]
    - [6.36, 7.18]
  - - [7.36, 7.18]
    - [8.33, 7.18]
  - - [8.33, 7.94]
    - [8.93, 7.94]
  - - [9.8, 7.94]
    - [13.66, 7.94]
  - - [14.54, 7.94]
    - [15.2, 7.94]
  - - [0.0, 8.33]
    - [1.44, 8.33]
  - - [2.33, 8.33]
    - [3.93, 8.33]
  - - [4.76, 8.33]
    - [7.11, 8.33]
  - - [7.96, 8.33]
    - [8.33, 8.33]
  - - [10.82, 10.4]
    - [15.2, 10.4]
  - - [0.0, 12.9]
    - [15.2, 12.9]
  - - [0.0, 0.0]
    - [0.0, 12.9]
  - - [2.72, 8.33]
    - [2.72, 12.9]
  - - [3.22, 0.0]
    - [3.22, 0.79]
  - - [3.22, 1.64]
    - [3.22, 2.99]
  - - [4.45, 2.99]
    - [4.45, 7.18]
  - - [5.13, 8.33]
    - [5.13, 12.9]
  - - [5.89, 0.0]
    - [5.89, 0.35]
  - - [5.89, 1.33]
    - [5.89, 2.99]
  - - [8.33, 0.0]
    - [8.33, 1.35]
  - - [8.33, 2.22]
    - [8.33, 4.61]
  - - [8.33, 5.52]
    - [8.33, 12.9]
  - - [10.82, 7.94]
    - [10.82, 9.05]
  - - [10.82, 9.86]
    - [10.82, 11.58]
  - - [10.82, 12.46]
    - [10.82, 12.9]
  - - [12.39, 0.0]
    - [12.39, 1.52]
  - - [12.39, 2.41]
    - [12.39, 7.94]
  - - [15.2, 0.0]
    - [15.2, 12.9]
  obstacles:
  - shape: cylinder
    center: [12.3, 9.88]
    radius: 0.19
    height: 0.6
    color: '#34495e'
  - shape: box
    center: [14.02, 10.04]
    size: [0.91, 0.52, 1.19]
    yaw_deg: 1.5
    color: '#16a085'
  - shape: box
    center: [9.31, 9.91]
    size: [1.44, 0.76, 0.77]
    yaw_deg: 80.6
    color: '#34495e'
  - shape: box
    center: [14.91, 4.68]
    size: [1.06, 0.36, 1.51]
    yaw_deg: 92.0
    color: '#16a085'
  - shape: box
    center: [14.02, 0.27]
    size: [1.6, 0.33, 1.65]
    yaw_deg: -1.0
    color: '#f1c40f'
  - shape: box
    center: [11.52, 5.96]
    size: [1.23, 0.67, 0.73]
    yaw_deg: 176.9
    color: '#2e4a62'
  - shape: cylinder
    center: [9.91, 7.01]
    radius: 0.2
    height: 0.79
    color: '#8e44ad'
  - shape: cylinder
    center: [11.36, 4.86]
    radius: 0.21
    height: 0.68
    color: '#2e4a62'
  - shape: cylinder
    center: [9.01, 5.9]
    radius: 0.19
    height: 0.63
    color: '#f1c40f'
  - shape: cylinder
    center: [10.39, 0.91]
    radius: 0.17
    height: 0.64
    color: '#c0392b'
  - shape: cylinder
    center: [11.96, 0.83]
    radius: 0.17
    height: 0.64
    color: '#34495e'
  - shape: cylinder
    center: [5.94, 7.91]
    radius: 0.18
    height: 0.49
    color: '#c0392b'
  - shape: cylinder
    center: [6.42, 11.18]
    radius: 0.26
    height: 0.54
    color: '#c0392b'
  - shape: cylinder
    center: [7.96, 11.02]
    radius: 0.2
    height: 0.54
    color: '#27ae60'
  - shape: cylinder
    center: [5.32, 4.92]
    radius: 0.23
    height: 0.45
    color: '#34495e'
  - shape: cylinder
    center: [5.51, 6.85]
    radius: 0.17
    height: 0.58
    color: '#16a085'
  - shape: cylinder
    center: [7.05, 5.56]
    radius: 0.2
    height: 0.47
    color: '#2e4a62'
  - shape: cylinder
    center: [7.73, 3.88]
    radius: 0.28
    height: 0.65
    color: '#c0392b'
  - shape: cylinder
    center: [6.6, 4.81]
    radius: 0.16
    height: 0.86
    color: '#27ae60'
  - shape: cylinder
    center: [1.91, 4.14]
    radius: 0.18
    height: 0.93
    color: '#27ae60'
  - shape: cylinder
    center: [5.18, 2.01]
    radius: 0.24
    height: 0.65
    color: '#f1c40f'
  - shape: box
    center: [0.74, 1.49]
    size: [0.51, 0.47, 0.88]
    yaw_deg: 37.8
    color: '#16a085'
episodes:
- id: deploy-010/000
  start: [11.88, 1.98]
  start_heading_deg: 118.1
  goal: [14.83, 9.18]
- id: deploy-010/001
  start: [11.78, 9.88]
  start_heading_deg: 124.2
  goal: [2.98, 5.18]
- id: deploy-010/002
  start: [2.98, 4.38]
  start_heading_deg: 64.2
  goal: [9.88, 12.23]
- id: deploy-010/003
  start: [14.28, 9.12]
  start_heading_deg: 2.0
  goal: [0.73, 5.08]
- id: deploy-010/004
  start: [12.23, 9.43]
  start_heading_deg: 44.5
  goal: [13.28, 1.88]
- id: deploy-010/005
  start: [10.12, 8.33]
  start_heading_deg: -172.2
  goal: [13.08, 9.47]
- id: deploy-010/006
  start: [4.83, 5.23]
  start_heading_deg: -165.1
  goal: [3.93, 11.43]
- id: deploy-010/007
  start: [7.68, 5.18]
  start_heading_deg: 37.5
  goal: [9.38, 1.73]
- id: deploy-010/008
  start: [11.28, 1.83]
  start_heading_deg: -123.4
  goal: [7.38, 11.62]
- id: deploy-010/009
  start: [3.98, 5.23]
  start_heading_deg: 158.0
  goal: [7.68, 2.48]
- id: deploy-010/010
  start: [3.18, 5.38]
  start_heading_deg: 28.9
  goal: [3.58, 1.93]
- id: deploy-010/011
  start: [10.62, 1.38]
  start_heading_deg: -120.7
  goal: [7.62, 8.43]
- id: deploy-010/012
  start: [12.98, 0.83]
  start_heading_deg: -108.6
  goal: [14.12, 5.83]
- id: deploy-010/013
  start: [9.08, 1.98]
  start_heading_deg: -146.8
  goal: [6.98, 10.38]
- id: deploy-010/014
  start: [11.48, 10.78]
  start_heading_deg: 42.3
  goal: [10.28, 11.28]
- id: deploy-010/015
  start: [1.03, 6.03]
  start_heading_deg: 84.5
  goal: [12.18, 11.98]
- id: deploy-010/016
  start: [14.73, 11.48]
  start_heading_deg: -13.9
  goal: [13.33, 3.38]
- id: deploy-010/017
  start: [9.43, 6.73]
  start_heading_deg: 31.8
  goal: [7.23, 2.18]
- id: deploy-010/018
  start: [13.98, 7.98]
  start_heading_deg: 30.6
  goal: [10.33, 7.38]
- id: deploy-010/019
  start: [1.68, 6.03]
  start_heading_deg: -154.9
  goal: [4.38, 11.03]
- id: deploy-010/020
  start: [5.53, 9.73]
  start_heading_deg: 66.8
  goal: [11.78, 6.93]
- id: deploy-010/021
  start: [10.98, 0.78]
  start_heading_deg: 167.3
  goal: [4.03, 3.88]
- id: deploy-010/022
  start: [0.53, 6.53]
  start_heading_deg: -98.9
  goal: [5.68, 1.03]
- id: deploy-010/023
  start: [3.33, 11.08]
  start_heading_deg: 127.1
  goal: [14.43, 11.98]
- id: deploy-010/024
  start: [6.48, 5.78]
  start_heading_deg: -134.6
  goal: [4.83, 4.78]
