# generated: askhelp scenarios generate --style transfer --seed 303 (scene 0)
format: askhelp-scenario/1
name: stata-floor-000
split: transfer
scene:
  size: [33.2, 14.0]
  wall_height: 3.2
  wall_thickness: 0.2
  floor_color: '#3b3f44'
  wall_color: '#9a9590'
  ceiling_color: '#bfc3c7'
  floor_texture: {kind: noise, color2: '#4c5158', scale: 1.0}
  wall_texture: {kind: noise, color2: '#6b6864', scale: 1.5}
  walls:
  - - [0.0, 0.0]
    - [33.2, 0.0]
  - - [29.26, 3.1]
    - [30.22, 3.1]
  - - [31.32, 3.1]
    - [33.2, 3.1]
  - - [0.0, 6.68]
    - [0.43, 6.68]
  - - [1.56, 6.68]
    - [4.59, 6.68]
  - - [5.54, 6.68]
    - [8.69, 6.68]
  - - [9.7, 6.68]
    - [11.94, 6.68]
  - - [15.26, 6.68]
    - [16.09, 6.68]
  - - [17.22, 6.68]
    - [27.39, 6.68]
  - - [28.35, 6.68]
    - [31.04, 6.68]
  - - [32.03, 6.68]
    - [33.2, 6.68]
  - - [0.0, 8.54]
    - [0.36, 8.54]
  - - [1.34, 8.54]
    - [3.59, 8.54]
  - - [4.65, 8.54]
    - [7.54, 8.54]
  - - [8.58, 8.54]
    - [12.41, 8.54]
  - - [13.45, 8.54]
    - [16.42, 8.54]
  - - [17.55, 8.54]
    - [19.23, 8.54]
  - - [20.19, 8.54]
    - [24.0, 8.54]
  - - [25.05, 8.54]
    - [30.78, 8.54]
  - - [31.79, 8.54]
    - [33.2, 8.54]
  - - [0.0, 14.0]
    - [33.2, 14.0]
  - - [0.0, 0.0]
    - [0.0, 14.0]
  - - [3.16, 8.54]
    - [3.16, 14.0]
  - - [3.29, 0.0]
    - [3.29, 6.68]
  - - [6.98, 8.54]
    - [6.98, 14.0]
  - - [7.32, 0.0]
    - [7.32, 6.68]
  - - [10.38, 0.0]
    - [10.38, 6.68]
  - - [11.0, 8.54]
    - [11.0, 14.0]
  - - [14.74, 8.54]
    - [14.74, 14.0]
  - - [15.73, 0.0]
    - [15.73, 4.69]
  - - [15.73, 5.75]
    - [15.73, 6.68]
  - - [17.6, 0.0]
    - [17.6, 4.25]
  - - [17.6, 5.3]
    - [17.6, 6.68]
  - - [18.4, 8.54]
    - [18.4, 14.0]
  - - [23.33, 8.54]
    - [23.33, 14.0]
  - - [25.66, 0.0]
    - [25.66, 6.68]
  - - [28.72, 8.54]
    - [28.72, 14.0]
  - - [29.26, 0.0]
    - [29.26, 6.68]
  - - [33.2, 0.0]
    - [33.2, 14.0]
  obstacles:
  - shape: cylinder
    center: [22.12, 8.08]
    radius: 0.28
    height: 3.2
    color: '#fdd835'
  - shape: box
    center: [0.37, 12.24]
    size: [0.8, 0.48, 1.36]
    yaw_deg: 91.4
    color: '#ff7043'
  - shape: cylinder
    center: [0.44, 10.16]
    radius: 0.23
    height: 3.2
    color: '#ff7043'
  - shape: cylinder
    center: [5.72, 10.75]
    radius: 0.26
    height: 3.2
    color: '#b0bec5'
  - shape: box
    center: [5.7, 13.56]
    size: [1.36, 0.62, 0.76]
    yaw_deg: -2.1
    color: '#cfd8dc'
  - shape: cylinder
    center: [7.44, 13.35]
    radius: 0.19
    height: 0.6
    color: '#1e88e5'
  - shape: cylinder
    center: [8.32, 11.23]
    radius: 0.34
    height: 3.2
    color: '#ff7043'
  - shape: cylinder
    center: [13.1, 10.86]
    radius: 0.17
    height: 0.64
    color: '#cfd8dc'
  - shape: cylinder
    center: [16.26, 12.13]
    radius: 0.19
    height: 0.55
    color: '#1e88e5'
  - shape: box
    center: [17.16, 13.5]
    size: [1.59, 0.73, 0.74]
    yaw_deg: 2.7
    color: '#ff7043'
  - shape: cylinder
    center: [16.91, 11.33]
    radius: 0.19
    height: 0.64
    color: '#fdd835'
  - shape: cylinder
    center: [22.23, 10.89]
    radius: 0.16
    height: 0.65
    color: '#ff7043'
  - shape: box
    center: [19.48, 12.48]
    size: [0.55, 0.5, 0.99]
    yaw_deg: 115.0
    color: '#1e88e5'
  - shape: box
    center: [22.19, 13.6]
    size: [0.92, 0.53, 1.31]
    yaw_deg: -2.5
    color: '#fdd835'
  - shape: box
    center: [18.84, 10.1]
    size: [1.36, 0.63, 0.73]
    yaw_deg: 90.9
    color: '#1e88e5'
  - shape: cylinder
    center: [27.37, 9.53]
    radius: 0.2
    height: 0.58
    color: '#cfd8dc'
  - shape: cylinder
    center: [27.52, 13.17]
    radius: 0.26
    height: 3.2
    color: '#fdd835'
  - shape: cylinder
    center: [26.09, 11.15]
    radius: 0.21
    height: 0.67
    color: '#1e88e5'
  - shape: cylinder
    center: [25.58, 9.69]
    radius: 0.27
    height: 3.2
    color: '#ff7043'
  - shape: cylinder
    center: [24.17, 10.6]
    radius: 0.33
    height: 3.2
    color: '#ff7043'
  - shape: cylinder
    center: [16.28, 3.43]
    radius: 0.33
    height: 3.2
    color: '#cfd8dc'
  - shape: box
    center: [0.73, 0.41]
    size: [0.94, 0.56, 1.38]
    yaw_deg: 2.3
    color: '#cfd8dc'
  - shape: box
    center: [2.02, 4.23]
    size: [0.47, 0.51, 0.89]
    yaw_deg: 30.0
    color: '#b0bec5'
  - shape: box
    center: [2.8, 1.1]
    size: [1.34, 0.72, 0.72]
    yaw_deg: 87.5
    color: '#fdd835'
  - shape: box
    center: [0.36, 5.15]
    size: [0.75, 0.47, 1.32]
    yaw_deg: 91.8
    color: '#1e88e5'
  - shape: box
    center: [0.5, 2.28]
    size: [1.24, 0.74, 0.72]
    yaw_deg: 91.9
    color: '#fdd835'
  - shape: box
    center: [6.86, 5.36]
    size: [1.59, 0.67, 0.73]
    yaw_deg: 88.9
    color: '#e53935'
  - shape: box
    center: [4.87, 0.49]
    size: [1.36, 0.73, 0.72]
    yaw_deg: -2.9
    color: '#fdd835'
  - shape: box
    center: [14.92, 0.98]
    size: [0.53, 0.53, 0.95]
    yaw_deg: 68.6
    color: '#1e88e5'
  - shape: box
    center: [22.79, 1.67]
    size: [0.46, 0.47, 0.94]
    yaw_deg: 106.5
    color: '#1e88e5'
  - shape: box
    center: [18.12, 1.46]
    size: [1.21, 0.77, 0.76]
    yaw_deg: 89.0
    color: '#e53935'
  - shape: box
    center: [25.22, 5.17]
    size: [1.33, 0.63, 0.73]
    yaw_deg: 87.3
    color: '#ff7043'
  - shape: box
    center: [25.28, 1.74]
    size: [1.11, 0.51, 1.09]
    yaw_deg: 89.7
    color: '#fdd835'
  - shape: box
    center: [18.34, 6.27]
    size: [0.74, 0.55, 1.01]
    yaw_deg: 0.6
    color: '#e53935'
  - shape: cylinder
    center: [21.31, 2.81]
    radius: 0.26
    height: 3.2
    color: '#fdd835'
  - shape: box
    center: [28.79, 3.49]
    size: [1.21, 0.68, 0.73]
    yaw_deg: 89.1
    color: '#ff7043'
  - shape: box
    center: [27.2, 0.51]
    size: [1.28, 0.75, 0.75]
    yaw_deg: 2.7
    color: '#e53935'
  - shape: box
    center: [32.76, 1.35]
    size: [1.3, 0.63, 0.76]
    yaw_deg: 87.4
    color: '#e53935'
episodes:
- id: stata-floor-000/000
  start: [27.33, 10.58]
  start_heading_deg: -99.7
  goal: [20.33, 0.73]
- id: stata-floor-000/001
  start: [24.73, 12.88]
  start_heading_deg: 162.5
  goal: [26.98, 4.38]
- id: stata-floor-000/002
  start: [30.88, 3.83]
  start_heading_deg: 109.6
  goal: [1.73, 7.43]
- id: stata-floor-000/003
  start: [28.23, 13.12]
  start_heading_deg: -112.7
  goal: [23.48, 3.12]
- id: stata-floor-000/004
  start: [1.23, 3.03]
  start_heading_deg: 69.7
  goal: [1.18, 12.88]
- id: stata-floor-000/005
  start: [4.73, 7.68]
  start_heading_deg: 43.4
  goal: [1.83, 12.18]
- id: stata-floor-000/006
  start: [32.52, 3.83]
  start_heading_deg: 98.0
  goal: [17.07, 0.43]
- id: stata-floor-000/007
  start: [30.03, 2.43]
  start_heading_deg: -91.8
  goal: [2.53, 7.43]
- id: stata-floor-000/008
  start: [25.18, 11.73]
  start_heading_deg: -56.5
  goal: [18.98, 7.33]
- id: stata-floor-000/009
  start: [4.12, 2.98]
  start_heading_deg: -78.3
  goal: [13.98, 7.23]
- id: stata-floor-000/010
  start: [30.73, 9.78]
  start_heading_deg: -66.1
  goal: [12.73, 9.03]
- id: stata-floor-000/011
  start: [7.83, 3.83]
  start_heading_deg: 95.3
  goal: [23.88, 6.33]
- id: stata-floor-000/012
  start: [26.28, 5.83]
  start_heading_deg: 3.3
  goal: [22.03, 2.88]
- id: stata-floor-000/013
  start: [1.53, 9.78]
  start_heading_deg: -29.1
  goal: [17.98, 3.68]
- id: stata-floor-000/014
  start: [12.08, 10.43]
  start_heading_deg: 115.0
  goal: [20.43, 8.03]
- id: stata-floor-000/015
  start: [8.72, 10.73]
  start_heading_deg: 164.3
  goal: [2.18, 1.03]
- id: stata-floor-000/016
  start: [6.38, 12.83]
  start_heading_deg: 49.2
  goal: [11.43, 5.12]
- id: stata-floor-000/017
  start: [5.62, 8.18]
  start_heading_deg: -61.3
  goal: [27.78, 3.12]
- id: stata-floor-000/018
  start: [32.23, 2.62]
  start_heading_deg: 55.2
  goal: [26.03, 4.58]
- id: stata-floor-000/019
  start: [11.18, 1.68]
  start_heading_deg: -95.7
  goal: [10.43, 7.18]
- id: stata-floor-000/020
  start: [23.58, 2.78]
  start_heading_deg: -102.2
  goal: [1.38, 12.28]
- id: stata-floor-000/021
  start: [20.53, 12.68]
  start_heading_deg: 57.6
  goal: [9.98, 7.23]
- id: stata-floor-000/022
  start: [21.48, 12.93]
  start_heading_deg: -68.5
  goal: [9.33, 12.73]
- id: stata-floor-000/023
  start: [29.33, 7.18]
  start_heading_deg: -128.5
  goal: [23.08, 0.62]
- id: stata-floor-000/024
  start: [27.23, 2.73]
  start_heading_deg: 159.5
  goal: [22.58, 2.83]
- id: stata-floor-000/025
  start: [26.38, 13.18]
  start_heading_deg: -65.5
  goal: [30.88, 8.08]
- id: stata-floor-000/026
  start: [22.58, 3.28]
  start_heading_deg: -95.9
  goal: [31.98, 11.93]
- id: stata-floor-000/027
  start: [22.18, 9.22]
  start_heading_deg: 132.1
  goal: [15.28, 11.28]
- id: stata-floor-000/028
  start: [10.23, 9.18]
  start_heading_deg: -1.5
  goal: [29.33, 7.73]
- id: stata-floor-000/029
  start: [26.38, 13.62]
  start_heading_deg: -3.3
  goal: [32.83, 10.62]
- id: stata-floor-000/030
  start: [13.43, 13.18]
  start_heading_deg: -170.9
  goal: [17.98, 12.08]
- id: stata-floor-000/031
  start: [29.38, 9.88]
  start_heading_deg: -126.4
  goal: [14.12, 7.98]
- id: stata-floor-000/032
  start: [8.83, 4.83]
  start_heading_deg: -76.0
  goal: [27.58, 11.43]
- id: stata-floor-000/033
  start: [17.12, 10.83]
  start_heading_deg: -153.8
  goal: [24.88, 3.38]
- id: stata-floor-000/034
  start: [19.53, 2.08]
  start_heading_deg: -103.8
  goal: [8.47, 13.53]
- id: stata-floor-000/035
  start: [32.08, 2.68]
  start_heading_deg: -64.5
  goal: [7.53, 10.98]
- id: stata-floor-000/036
  start: [18.88, 2.68]
  start_heading_deg: 139.2
  goal: [29.53, 9.47]
- id: stata-floor-000/037
  start: [17.57, 12.23]
  start_heading_deg: 94.5
  goal: [31.83, 2.18]
- id: stata-floor-000/038
  start: [10.28, 9.88]
  start_heading_deg: 154.0
  goal: [27.08, 11.03]
- id: stata-floor-000/039
  start: [5.08, 10.83]
  start_heading_deg: 65.3
  goal: [9.08, 3.38]
- id: stata-floor-000/040
  start: [9.88, 13.53]
  start_heading_deg: -145.5
  goal: [31.03, 7.23]
- id: stata-floor-000/041
  start: [26.78, 5.83]
  start_heading_deg: 14.8
  goal: [19.78, 4.78]
- id: stata-floor-000/042
  start: [30.53, 0.73]
  start_heading_deg: -70.3
  goal: [15.43, 7.58]
- id: stata-floor-000/043
  start: [9.83, 2.62]
  start_heading_deg: -129.7
  goal: [13.33, 10.53]
- id: stata-floor-000/044
  start: [20.68, 1.12]
  start_heading_deg: -24.4
  goal: [24.28, 12.12]
- id: stata-floor-000/045
  start: [13.78, 13.53]
  start_heading_deg: 109.0
  goal: [29.23, 13.43]
- id: stata-floor-000/046
  start: [24.98, 9.33]
  start_heading_deg: -125.6
  goal: [28.28, 4.83]
- id: stata-floor-000/047
  start: [4.28, 2.73]
  start_heading_deg: 143.0
  goal: [31.83, 6.18]
- id: stata-floor-000/048
  start: [7.83, 4.28]
  start_heading_deg: 1.5
  goal: [29.83, 9.53]
- id: stata-floor-000/049
  start: [30.38, 5.73]
  start_heading_deg: 152.2
  goal: [25.12, 12.08]
- id: stata-floor-000/050
  start: [18.93, 11.58]
  start_heading_deg: 118.4
  goal: [28.12, 10.03]
- id: stata-floor-000/051
  start: [29.68, 11.83]
  start_heading_deg: -18.6
  goal: [16.88, 3.88]
- id: stata-floor-000/052
  start: [30.98, 1.53]
  start_heading_deg: -57.6
  goal: [4.03, 5.93]
- id: stata-floor-000/053
  start: [29.38, 7.48]
  start_heading_deg: -157.4
  goal: [29.33, 9.18]
- id: stata-floor-000/054
  start: [26.28, 8.03]
  start_heading_deg: 172.0
  goal: [29.98, 2.68]
