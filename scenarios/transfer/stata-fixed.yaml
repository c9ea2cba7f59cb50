# the 14 fixed transfer episodes (askhelp scenarios bundle)
format: askhelp-scenario/1
name: stata-fixed
split: transfer
scene:
  size: [29.3, 15.3]
  wall_height: 3.2
  wall_thickness: 0.2
  floor_color: '#2f3236'
  wall_color: '#7d7f82'
  ceiling_color: '#bfc3c7'
  floor_texture: {kind: tiles, color2: '#3d4146', scale: 1.0}
  wall_texture: {kind: noise, color2: '#57585b', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [29.3, 0.0]
  - - [0.0, 6.16]
    - [1.36, 6.16]
  - - [2.47, 6.16]
    - [4.54, 6.16]
  - - [5.63, 6.16]
    - [9.23, 6.16]
  - - [10.27, 6.16]
    - [27.38, 6.16]
  - - [28.33, 6.16]
    - [29.3, 6.16]
  - - [0.0, 8.44]
    - [1.38, 8.44]
  - - [2.35, 8.44]
    - [8.33, 8.44]
  - - [9.47, 8.44]
    - [11.45, 8.44]
  - - [12.47, 8.44]
    - [15.42, 8.44]
  - - [16.42, 8.44]
    - [19.79, 8.44]
  - - [20.78, 8.44]
    - [26.86, 8.44]
  - - [27.92, 8.44]
    - [29.3, 8.44]
  - - [22.73, 11.45]
    - [26.76, 11.45]
  - - [27.9, 11.45]
    - [29.3, 11.45]
  - - [18.39, 11.67]
    - [22.73, 11.67]
  - - [5.04, 11.7]
    - [5.92, 11.7]
  - - [6.95, 11.7]
    - [10.14, 11.7]
  - - [0.0, 11.82]
    - [1.93, 11.82]
  - - [2.98, 11.82]
    - [5.04, 11.82]
  - - [10.14, 12.23]
    - [10.62, 12.23]
  - - [12.91, 12.23]
    - [14.0, 12.23]
  - - [0.0, 15.3]
    - [29.3, 15.3]
  - - [0.0, 0.0]
    - [0.0, 15.3]
  - - [3.33, 0.0]
    - [3.33, 6.16]
  - - [5.04, 8.44]
    - [5.04, 15.3]
  - - [7.55, 0.0]
    - [7.55, 6.16]
  - - [10.14, 8.44]
    - [10.14, 15.3]
  - - [13.01, 0.0]
    - [13.01, 2.34]
  - - [13.01, 3.46]
    - [13.01, 6.16]
  - - [14.0, 8.44]
    - [14.0, 15.3]
  - - [15.01, 0.0]
    - [15.01, 3.48]
  - - [15.01, 4.59]
    - [15.01, 6.16]
  - - [18.39, 8.44]
    - [18.39, 13.52]
  - - [18.39, 14.55]
    - [18.39, 15.3]
  - - [22.73, 8.44]
    - [22.73, 15.3]
  - - [23.4, 0.0]
    - [23.4, 6.16]
  - - [29.3, 0.0]
    - [29.3, 15.3]
  obstacles:
  - shape: box
    center: [2.76, 9.44]
    size: [0.49, 0.48, 0.92]
    yaw_deg: 132.9
    color: '#b0bec5'
  - shape: cylinder
    center: [0.86, 10.25]
    radius: 0.22
    height: 0.46
    color: '#fdd835'
  - shape: box
    center: [3.19, 14.6]
    size: [0.49, 0.53, 0.95]
    yaw_deg: 127.3
    color: '#e53935'
  - shape: box
    center: [4.58, 13.05]
    size: [1.42, 0.66, 0.74]
    yaw_deg: 90.0
    color: '#1e88e5'
  - shape: cylinder
    center: [0.73, 13.99]
    radius: 0.32
    height: 3.2
    color: '#fdd835'
  - shape: box
    center: [6.06, 8.87]
    size: [0.64, 0.59, 1.23]
    yaw_deg: -3.0
    color: '#fdd835'
  - shape: cylinder
    center: [8.11, 10.88]
    radius: 0.17
    height: 0.45
    color: '#ff7043'
  - shape: box
    center: [10.62, 10.98]
    size: [1.41, 0.7, 0.73]
    yaw_deg: 87.2
    color: '#cfd8dc'
  - shape: box
    center: [10.62, 13.19]
    size: [1.5, 0.69, 0.74]
    yaw_deg: 92.5
    color: '#ff7043'
  - shape: box
    center: [11.7, 14.91]
    size: [1.14, 0.51, 1.27]
    yaw_deg: -1.3
    color: '#e53935'
  - shape: box
    center: [17.87, 11.85]
    size: [1.43, 0.78, 0.73]
    yaw_deg: 92.1
    color: '#e53935'
  - shape: cylinder
    center: [16.33, 13.54]
    radius: 0.28
    height: 3.2
    color: '#1e88e5'
  - shape: box
    center: [14.43, 10.52]
    size: [1.48, 0.6, 0.74]
    yaw_deg: 89.0
    color: '#e53935'
  - shape: box
    center: [22.36, 9.84]
    size: [0.69, 0.48, 1.14]
    yaw_deg: 89.2
    color: '#e53935'
  - shape: cylinder
    center: [20.64, 13.15]
    radius: 0.17
    height: 0.48
    color: '#1e88e5'
  - shape: box
    center: [21.55, 14.88]
    size: [1.14, 0.57, 1.05]
    yaw_deg: -0.5
    color: '#cfd8dc'
  - shape: box
    center: [24.0, 9.25]
    size: [0.52, 0.53, 1.0]
    yaw_deg: 169.1
    color: '#b0bec5'
  - shape: box
    center: [23.53, 14.9]
    size: [0.91, 0.53, 0.94]
    yaw_deg: -0.9
    color: '#b0bec5'
  - shape: box
    center: [28.86, 13.85]
    size: [1.44, 0.63, 0.74]
    yaw_deg: 90.0
    color: '#b0bec5'
  - shape: cylinder
    center: [14.64, 3.11]
    radius: 0.18
    height: 0.7
    color: '#b0bec5'
  - shape: cylinder
    center: [13.9, 1.34]
    radius: 0.25
    height: 0.47
    color: '#ff7043'
  - shape: cylinder
    center: [5.51, 3.3]
    radius: 0.23
    height: 0.45
    color: '#e53935'
  - shape: cylinder
    center: [4.31, 1.11]
    radius: 0.32
    height: 3.2
    color: '#ff7043'
  - shape: cylinder
    center: [8.16, 3.86]
    radius: 0.23
    height: 3.2
    color: '#fdd835'
  - shape: box
    center: [12.65, 1.41]
    size: [0.96, 0.46, 1.29]
    yaw_deg: 91.0
    color: '#cfd8dc'
  - shape: cylinder
    center: [8.14, 2.79]
    radius: 0.31
    height: 3.2
    color: '#ff7043'
  - shape: box
    center: [9.6, 0.45]
    size: [1.26, 0.63, 0.76]
    yaw_deg: -0.1
    color: '#cfd8dc'
  - shape: box
    center: [12.49, 4.79]
    size: [1.44, 0.78, 0.74]
    yaw_deg: 87.1
    color: '#ff7043'
  - shape: box
    center: [10.37, 2.64]
    size: [0.46, 0.51, 0.92]
    yaw_deg: 68.5
    color: '#fdd835'
  - shape: cylinder
    center: [11.06, 4.13]
    radius: 0.17
    height: 0.67
    color: '#cfd8dc'
  - shape: box
    center: [22.95, 5.05]
    size: [1.21, 0.63, 0.74]
    yaw_deg: 89.3
    color: '#b0bec5'
  - shape: cylinder
    center: [20.6, 0.59]
    radius: 0.22
    height: 0.7
    color: '#cfd8dc'
  - shape: cylinder
    center: [21.64, 2.3]
    radius: 0.34
    height: 3.2
    color: '#cfd8dc'
  - shape: box
    center: [23.84, 2.32]
    size: [1.36, 0.63, 0.72]
    yaw_deg: 87.6
    color: '#1e88e5'
  - shape: box
    center: [28.85, 3.13]
    size: [1.27, 0.65, 0.74]
    yaw_deg: 87.1
    color: '#ff7043'
  - shape: cylinder
    center: [26.54, 5.15]
    radius: 0.26
    height: 3.2
    color: '#b0bec5'
  - shape: cylinder
    center: [28.23, 1.36]
    radius: 0.19
    height: 0.47
    color: '#b0bec5'
  - shape: box
    center: [26.57, 1.45]
    size: [0.54, 0.53, 0.93]
    yaw_deg: 144.6
    color: '#fdd835'
episodes:
- id: stata-fixed/000
  start: [27.62, 5.33]
  start_heading_deg: -90.7
  goal: [5.23, 0.62]
- id: stata-fixed/001
  start: [2.53, 1.43]
  start_heading_deg: -90.0
  goal: [17.43, 7.93]
- id: stata-fixed/002
  start: [10.88, 5.53]
  start_heading_deg: 21.9
  goal: [19.88, 3.73]
- id: stata-fixed/003
  start: [26.23, 10.98]
  start_heading_deg: -57.5
  goal: [9.28, 2.38]
- id: stata-fixed/004
  start: [22.83, 3.33]
  start_heading_deg: 102.1
  goal: [16.98, 10.53]
- id: stata-fixed/005
  start: [19.58, 13.08]
  start_heading_deg: 46.8
  goal: [24.23, 14.12]
- id: stata-fixed/006
  start: [1.68, 4.38]
  start_heading_deg: 155.8
  goal: [18.73, 14.53]
- id: stata-fixed/007
  start: [17.93, 5.83]
  start_heading_deg: 162.6
  goal: [1.68, 7.18]
- id: stata-fixed/008
  start: [18.57, 7.48]
  start_heading_deg: -83.4
  goal: [16.18, 5.43]
- id: stata-fixed/009
  start: [4.78, 4.42]
  start_heading_deg: -96.7
  goal: [24.23, 3.58]
- id: stata-fixed/010
  start: [5.68, 12.62]
  start_heading_deg: -84.0
  goal: [15.58, 11.18]
- id: stata-fixed/011
  start: [15.43, 12.88]
  start_heading_deg: 12.8
  goal: [25.23, 3.88]
- id: stata-fixed/012
  start: [3.83, 14.88]
  start_heading_deg: -113.4
  goal: [28.48, 5.23]
- id: stata-fixed/013
  start: [6.28, 0.62]
  start_heading_deg: 140.3
  goal: [19.48, 9.53]
