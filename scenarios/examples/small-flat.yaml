# A hand-written scenario in the plain askhelp-scenario/1 form (see README, "Scenario format").
format: askhelp-scenario/1
name: small-flat          # unique id
split: val                # train | val | transfer | any other label
scene:
  size: [10.0, 8.0]       # floor spans x in [0, 10], y in [0, 8], metres
  wall_height: 2.5        # optional
  wall_thickness: 0.15    # optional
  floor_color: "#8a8a8a"  # optional
  wall_color: "#d9d4c7"   # optional
  walls:                  # segments [[x1, y1], [x2, y2]]; no boundary is added implicitly
    - [[0, 0], [10, 0]]
    - [[10, 0], [10, 8]]
    - [[10, 8], [0, 8]]
    - [[0, 8], [0, 0]]
    - [[4, 0], [4, 3.2]]
    - [[4, 4.4], [4, 8]]
  obstacles:
    - {shape: box, center: [2.0, 6.0], size: [1.2, 0.6, 0.75], yaw_deg: 15, color: "#7b4a2a"}
    - {shape: cylinder, center: [7.5, 2.0], radius: 0.3, height: 1.0, color: "#335577"}
episodes:                 # heading: degrees counter-clockwise from +x
  - {start: [1.0, 1.0], start_heading_deg: 90, goal: [8.5, 6.5]}
  - {start: [8.5, 1.0], start_heading_deg: 180, goal: [1.5, 4.0]}
  - {start: [2.0, 2.0], start_heading_deg: 0, goal: [6.0, 1.0]}
