# generated: askhelp scenarios generate --style transfer --seed 303 (scene 1)
format: askhelp-scenario/1
name: stata-floor-001
split: transfer
scene:
  size: [30.6, 15.4]
  wall_height: 3.2
  wall_thickness: 0.2
  floor_color: '#4a4d52'
  wall_color: '#9a9590'
  ceiling_color: '#bfc3c7'
  floor_texture: {kind: tiles, color2: '#60646a', scale: 1.0}
  wall_texture: {kind: noise, color2: '#6b6864', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [30.6, 0.0]
  - - [0.0, 6.19]
    - [3.09, 6.19]
  - - [4.11, 6.19]
    - [5.41, 6.19]
  - - [6.55, 6.19]
    - [11.57, 6.19]
  - - [12.7, 6.19]
    - [14.84, 6.19]
  - - [15.99, 6.19]
    - [20.45, 6.19]
  - - [21.51, 6.19]
    - [26.38, 6.19]
  - - [30.03, 6.19]
    - [30.6, 6.19]
  - - [0.0, 8.43]
    - [2.52, 8.43]
  - - [3.5, 8.43]
    - [5.32, 8.43]
  - - [6.41, 8.43]
    - [10.93, 8.43]
  - - [12.02, 8.43]
    - [15.13, 8.43]
  - - [16.11, 8.43]
    - [18.37, 8.43]
  - - [19.37, 8.43]
    - [21.67, 8.43]
  - - [22.75, 8.43]
    - [28.14, 8.43]
  - - [29.25, 8.43]
    - [30.6, 8.43]
  - - [0.0, 11.57]
    - [1.59, 11.57]
  - - [2.67, 11.57]
    - [4.68, 11.57]
  - - [10.13, 11.7]
    - [12.0, 11.7]
  - - [13.11, 11.7]
    - [13.48, 11.7]
  - - [26.43, 11.91]
    - [27.84, 11.91]
  - - [28.8, 11.91]
    - [30.6, 11.91]
  - - [17.04, 12.03]
    - [19.4, 12.03]
  - - [20.44, 12.03]
    - [21.18, 12.03]
  - - [0.0, 15.4]
    - [30.6, 15.4]
  - - [0.0, 0.0]
    - [0.0, 15.4]
  - - [4.42, 0.0]
    - [4.42, 6.19]
  - - [4.68, 8.43]
    - [4.68, 15.4]
  - - [9.28, 0.0]
    - [9.28, 6.19]
  - - [10.13, 8.43]
    - [10.13, 9.02]
  - - [10.13, 10.06]
    - [10.13, 15.4]
  - - [13.48, 8.43]
    - [13.48, 15.4]
  - - [14.4, 0.0]
    - [14.4, 6.19]
  - - [16.41, 0.0]
    - [16.41, 1.43]
  - - [16.41, 2.57]
    - [16.41, 6.19]
  - - [17.04, 8.43]
    - [17.04, 15.4]
  - - [21.18, 8.43]
    - [21.18, 15.4]
  - - [25.78, 0.0]
    - [25.78, 6.19]
  - - [26.43, 8.43]
    - [26.43, 15.4]
  - - [30.6, 0.0]
    - [30.6, 15.4]
  obstacles:
  - shape: cylinder
    center: [2.72, 14.21]
    radius: 0.19
    height: 0.7
    color: '#cfd8dc'
  - shape: box
    center: [0.77, 11.99]
    size: [1.08, 0.57, 0.92]
    yaw_deg: 0.2
    color: '#e53935'
  - shape: cylinder
    center: [4.09, 13.5]
    radius: 0.18
    height: 0.66
    color: '#fdd835'
  - shape: cylinder
    center: [6.43, 11.63]
    radius: 0.19
    height: 0.46
    color: '#fdd835'
  - shape: box
    center: [9.65, 13.62]
    size: [1.47, 0.7, 0.73]
    yaw_deg: 89.5
    color: '#cfd8dc'
  - shape: box
    center: [13.03, 9.76]
    size: [1.37, 0.64, 0.73]
    yaw_deg: 92.8
    color: '#b0bec5'
  - shape: box
    center: [11.47, 10.6]
    size: [0.53, 0.47, 0.95]
    yaw_deg: 68.5
    color: '#b0bec5'
  - shape: cylinder
    center: [14.31, 9.7]
    radius: 0.25
    height: 3.2
    color: '#e53935'
  - shape: cylinder
    center: [14.89, 15.0]
    radius: 0.17
    height: 0.58
    color: '#cfd8dc'
  - shape: box
    center: [13.96, 12.82]
    size: [1.36, 0.7, 0.74]
    yaw_deg: 87.7
    color: '#1e88e5'
  - shape: cylinder
    center: [18.88, 12.87]
    radius: 0.16
    height: 0.58
    color: '#ff7043'
  - shape: cylinder
    center: [17.59, 13.1]
    radius: 0.25
    height: 0.69
    color: '#b0bec5'
  - shape: box
    center: [24.69, 14.13]
    size: [0.5, 0.49, 0.96]
    yaw_deg: 162.8
    color: '#ff7043'
  - shape: box
    center: [25.18, 9.29]
    size: [0.55, 0.49, 0.93]
    yaw_deg: 111.7
    color: '#cfd8dc'
  - shape: box
    center: [24.24, 11.37]
    size: [0.45, 0.51, 0.9]
    yaw_deg: 94.2
    color: '#cfd8dc'
  - shape: box
    center: [23.05, 13.59]
    size: [0.5, 0.5, 0.95]
    yaw_deg: 178.2
    color: '#1e88e5'
  - shape: cylinder
    center: [28.28, 10.72]
    radius: 0.24
    height: 3.2
    color: '#b0bec5'
  - shape: box
    center: [30.23, 10.28]
    size: [0.73, 0.49, 1.06]
    yaw_deg: 88.8
    color: '#e53935'
  - shape: cylinder
    center: [29.66, 13.65]
    radius: 0.26
    height: 3.2
    color: '#1e88e5'
  - shape: box
    center: [27.25, 14.91]
    size: [1.27, 0.71, 0.74]
    yaw_deg: -0.7
    color: '#e53935'
  - shape: cylinder
    center: [14.9, 4.66]
    radius: 0.24
    height: 3.2
    color: '#b0bec5'
  - shape: box
    center: [3.92, 1.82]
    size: [1.41, 0.74, 0.75]
    yaw_deg: 91.6
    color: '#ff7043'
  - shape: box
    center: [2.21, 4.87]
    size: [0.48, 0.48, 1.0]
    yaw_deg: 152.9
    color: '#cfd8dc'
  - shape: box
    center: [8.77, 1.24]
    size: [1.54, 0.75, 0.75]
    yaw_deg: 92.1
    color: '#b0bec5'
  - shape: box
    center: [6.68, 3.12]
    size: [0.53, 0.47, 0.87]
    yaw_deg: 66.8
    color: '#e53935'
  - shape: box
    center: [12.33, 2.94]
    size: [0.53, 0.49, 0.9]
    yaw_deg: 18.6
    color: '#1e88e5'
  - shape: cylinder
    center: [13.71, 4.55]
    radius: 0.31
    height: 3.2
    color: '#ff7043'
  - shape: box
    center: [25.26, 4.65]
    size: [1.37, 0.78, 0.73]
    yaw_deg: 90.1
    color: '#1e88e5'
  - shape: cylinder
    center: [22.42, 5.12]
    radius: 0.27
    height: 3.2
    color: '#ff7043'
  - shape: box
    center: [25.37, 0.76]
    size: [0.82, 0.56, 1.32]
    yaw_deg: 91.5
    color: '#b0bec5'
  - shape: box
    center: [20.1, 0.47]
    size: [1.28, 0.68, 0.74]
    yaw_deg: -2.6
    color: '#cfd8dc'
  - shape: cylinder
    center: [18.56, 2.33]
    radius: 0.23
    height: 0.44
    color: '#cfd8dc'
  - shape: cylinder
    center: [21.67, 4.29]
    radius: 0.32
    height: 3.2
    color: '#1e88e5'
  - shape: box
    center: [18.62, 1.13]
    size: [0.46, 0.54, 0.89]
    yaw_deg: 109.3
    color: '#ff7043'
  - shape: box
    center: [26.88, 4.88]
    size: [0.5, 0.5, 0.98]
    yaw_deg: 165.0
    color: '#1e88e5'
  - shape: box
    center: [29.06, 4.65]
    size: [0.47, 0.45, 0.86]
    yaw_deg: 58.9
    color: '#ff7043'
  - shape: cylinder
    center: [29.97, 5.4]
    radius: 0.22
    height: 0.46
    color: '#cfd8dc'
episodes:
- id: stata-floor-001/000
  start: [8.93, 4.03]
  start_heading_deg: 145.0
  goal: [27.38, 9.93]
- id: stata-floor-001/001
  start: [7.28, 5.58]
  start_heading_deg: -17.2
  goal: [28.28, 7.93]
- id: stata-floor-001/002
  start: [20.98, 1.58]
  start_heading_deg: 161.3
  goal: [9.88, 1.18]
- id: stata-floor-001/003
  start: [28.68, 1.18]
  start_heading_deg: -166.2
  goal: [8.47, 9.83]
- id: stata-floor-001/004
  start: [13.68, 5.62]
  start_heading_deg: 125.2
  goal: [11.68, 9.22]
- id: stata-floor-001/005
  start: [9.62, 7.48]
  start_heading_deg: -45.1
  goal: [11.43, 13.78]
- id: stata-floor-001/006
  start: [17.48, 10.48]
  start_heading_deg: -94.5
  goal: [3.43, 9.08]
- id: stata-floor-001/007
  start: [24.68, 1.73]
  start_heading_deg: -2.0
  goal: [24.88, 13.58]
- id: stata-floor-001/008
  start: [3.88, 14.23]
  start_heading_deg: -46.6
  goal: [20.23, 4.48]
- id: stata-floor-001/009
  start: [11.12, 14.12]
  start_heading_deg: 4.4
  goal: [27.43, 6.78]
- id: stata-floor-001/010
  start: [29.83, 11.58]
  start_heading_deg: 125.0
  goal: [19.88, 1.33]
- id: stata-floor-001/011
  start: [8.03, 6.68]
  start_heading_deg: -129.5
  goal: [22.83, 7.58]
- id: stata-floor-001/012
  start: [17.43, 5.03]
  start_heading_deg: 72.9
  goal: [7.88, 0.58]
- id: stata-floor-001/013
  start: [11.58, 3.43]
  start_heading_deg: -66.0
  goal: [23.73, 3.58]
- id: stata-floor-001/014
  start: [28.58, 8.58]
  start_heading_deg: -68.5
  goal: [7.38, 13.78]
- id: stata-floor-001/015
  start: [15.98, 1.07]
  start_heading_deg: -80.6
  goal: [6.18, 0.38]
- id: stata-floor-001/016
  start: [23.83, 1.28]
  start_heading_deg: 104.3
  goal: [6.58, 7.73]
- id: stata-floor-001/017
  start: [3.38, 8.83]
  start_heading_deg: 82.3
  goal: [12.08, 5.08]
- id: stata-floor-001/018
  start: [8.33, 3.78]
  start_heading_deg: 103.3
  goal: [15.53, 2.83]
- id: stata-floor-001/019
  start: [22.08, 14.68]
  start_heading_deg: 66.7
  goal: [14.98, 14.23]
- id: stata-floor-001/020
  start: [26.98, 12.53]
  start_heading_deg: -119.1
  goal: [23.08, 10.98]
- id: stata-floor-001/021
  start: [19.83, 3.38]
  start_heading_deg: 103.6
  goal: [11.58, 1.83]
- id: stata-floor-001/022
  start: [29.43, 2.38]
  start_heading_deg: -47.6
  goal: [3.08, 1.43]
- id: stata-floor-001/023
  start: [29.83, 6.88]
  start_heading_deg: -30.5
  goal: [1.98, 14.62]
- id: stata-floor-001/024
  start: [8.62, 10.33]
  start_heading_deg: 90.1
  goal: [6.43, 8.08]
- id: stata-floor-001/025
  start: [15.62, 13.78]
  start_heading_deg: -84.2
  goal: [0.93, 5.58]
- id: stata-floor-001/026
  start: [20.48, 11.28]
  start_heading_deg: 155.6
  goal: [23.12, 3.88]
- id: stata-floor-001/027
  start: [19.58, 12.88]
  start_heading_deg: 20.3
  goal: [9.68, 9.22]
- id: stata-floor-001/028
  start: [29.03, 13.68]
  start_heading_deg: 116.2
  goal: [24.03, 1.48]
- id: stata-floor-001/029
  start: [10.43, 9.62]
  start_heading_deg: -23.4
  goal: [19.07, 10.03]
- id: stata-floor-001/030
  start: [14.68, 10.98]
  start_heading_deg: 70.2
  goal: [1.38, 13.38]
- id: stata-floor-001/031
  start: [6.78, 11.23]
  start_heading_deg: 112.3
  goal: [23.93, 14.12]
- id: stata-floor-001/032
  start: [20.73, 14.33]
  start_heading_deg: -31.6
  goal: [21.83, 12.68]
- id: stata-floor-001/033
  start: [11.78, 7.03]
  start_heading_deg: -131.3
  goal: [15.78, 14.93]
- id: stata-floor-001/034
  start: [11.08, 4.88]
  start_heading_deg: -85.8
  goal: [21.88, 14.73]
- id: stata-floor-001/035
  start: [27.08, 7.68]
  start_heading_deg: -45.5
  goal: [24.08, 3.98]
- id: stata-floor-001/036
  start: [24.08, 14.68]
  start_heading_deg: -85.4
  goal: [16.07, 6.93]
- id: stata-floor-001/037
  start: [8.72, 5.08]
  start_heading_deg: -97.0
  goal: [11.12, 7.68]
- id: stata-floor-001/038
  start: [23.98, 3.08]
  start_heading_deg: -11.5
  goal: [9.83, 2.83]
- id: stata-floor-001/039
  start: [23.88, 4.67]
  start_heading_deg: 150.5
  goal: [23.58, 12.28]
- id: stata-floor-001/040
  start: [16.03, 3.58]
  start_heading_deg: -140.0
  goal: [1.62, 6.83]
- id: stata-floor-001/041
  start: [23.08, 6.83]
  start_heading_deg: 173.9
  goal: [29.53, 2.12]
- id: stata-floor-001/042
  start: [5.78, 8.93]
  start_heading_deg: -179.4
  goal: [9.03, 13.83]
- id: stata-floor-001/043
  start: [11.23, 12.43]
  start_heading_deg: -90.3
  goal: [2.23, 6.62]
- id: stata-floor-001/044
  start: [22.23, 13.43]
  start_heading_deg: -147.5
  goal: [18.98, 9.22]
- id: stata-floor-001/045
  start: [10.08, 8.08]
  start_heading_deg: -16.5
  goal: [27.33, 3.38]
- id: stata-floor-001/046
  start: [13.93, 1.12]
  start_heading_deg: -151.8
  goal: [3.48, 10.48]
- id: stata-floor-001/047
  start: [16.82, 7.83]
  start_heading_deg: 174.2
  goal: [20.23, 13.98]
- id: stata-floor-001/048
  start: [10.93, 10.58]
  start_heading_deg: -153.8
  goal: [8.43, 7.18]
- id: stata-floor-001/049
  start: [14.78, 11.53]
  start_heading_deg: 154.7
  goal: [9.03, 12.23]
- id: stata-floor-001/050
  start: [20.73, 12.53]
  start_heading_deg: 139.6
  goal: [7.08, 9.53]
- id: stata-floor-001/051
  start: [11.98, 14.48]
  start_heading_deg: 59.4
  goal: [25.93, 6.88]
- id: stata-floor-001/052
  start: [19.03, 7.88]
  start_heading_deg: -149.0
  goal: [14.98, 0.78]
- id: stata-floor-001/053
  start: [14.88, 13.73]
  start_heading_deg: 95.2
  goal: [26.68, 5.53]
- id: stata-floor-001/054
  start: [9.47, 10.73]
  start_heading_deg: -106.8
  goal: [10.23, 2.58]
