name: AC14-FZK-Haus
start: floor0-09
floors:
  floor0:
    name: Ground floor
    z: 0
    plan: ../assets/house/plans/floor0.png
    extent: [-0.5, -0.5, 12.5, 10.5]
  floor1:
    name: Floor 1
    z: 2.7
    plan: ../assets/house/plans/floor1.png
    extent: [-1, -0.5, 13, 10.5]
nodes:
- id: floor0-01
  position: [1, 1, 1.6]
  floor: floor0
  faces: ../assets/house/nodes/floor0-01/{face}.jpg
  view: {yaw: 70, pitch: -10, roll: 0, fov: 90}
  links: [floor0-02, floor0-07, floor0-08]
- id: floor0-02
  position: [3, 1, 1.6]
  floor: floor0
  faces: ../assets/house/nodes/floor0-02/{face}.jpg
  view: {yaw: 70, pitch: -10, roll: 0, fov: 90}
  links: [floor0-03, floor0-08, floor0-09]
- id: floor0-03
  position: [5, 1, 1.6]
  floor: floor0
  faces: ../assets/house/nodes/floor0-03/{face}.jpg
  view: {yaw: 80, pitch: -10, roll: 0, fov: 90}
  links: [floor0-04, floor0-09, floor0-10]
- id: floor0-04
  position: [7, 1, 1.6]
  floor: floor0
  faces: ../assets/house/nodes/floor0-04/{face}.jpg
  view: {yaw: 280, pitch: -10, roll: 0, fov: 90}
  links: [floor0-05, floor0-11]
- id: floor0-05
  position: [9, 1, 1.6]
  floor: floor0
  faces: ../assets/house/nodes/floor0-05/{face}.jpg
  view: {yaw: 290, pitch: -10, roll: 0, fov: 90}
  links: [floor0-06, floor0-11]
- id: floor0-06
  position: [11, 1, 1.6]
  floor: floor0
  faces: ../assets/house/nodes/floor0-06/{face}.jpg
  view: {yaw: 290, pitch: -10, roll: 0, fov: 90}
- id: floor0-07
  position: [1, 3, 1.6]
  floor: floor0
  faces: ../assets/house/nodes/floor0-07/{face}.jpg
  view: {yaw: 100, pitch: -10, roll: 0, fov: 90}
  links: [floor0-08, floor0-02]
- id: floor0-08
  position: [3, 3, 1.6]
  floor: floor0
  faces: ../assets/house/nodes/floor0-08/{face}.jpg
  view: {yaw: 100, pitch: -10, roll: 0, fov: 90}
  links: [floor0-09, floor0-03]
- id: floor0-09
  position: [5, 3, 1.6]
  floor: floor0
  faces: ../assets/house/nodes/floor0-09/{face}.jpg
  view: {yaw: 100, pitch: -10, roll: 0, fov: 90}
  links: [floor0-10, floor0-15, floor0-16, floor0-04]
- id: floor0-10
  position: [7, 3, 1.6]
  floor: floor0
  faces: ../assets/house/nodes/floor0-10/{face}.jpg
  view: {yaw: 260, pitch: -10, roll: 0, fov: 90}
  links: [floor0-16]
- id: floor0-11
  position: [9, 3, 1.6]
  floor: floor0
  faces: ../assets/house/nodes/floor0-11/{face}.jpg
  view: {yaw: 270, pitch: -10, roll: 0, fov: 90}
  links: [floor0-06, floor1-04]
- id: floor0-12
  position: [11, 3, 1.6]
  floor: floor0
  faces: ../assets/house/nodes/floor0-12/{face}.jpg
  view: {yaw: 260, pitch: -10, roll: 0, fov: 90}
- id: floor0-13
  position: [1, 5, 1.6]
  floor: floor0
  faces: ../assets/house/nodes/floor0-13/{face}.jpg
  view: {yaw: 90, pitch: -10, roll: 0, fov: 90}
  links: [floor0-14]
- id: floor0-14
  position: [3, 5, 1.6]
  floor: floor0
  faces: ../assets/house/nodes/floor0-14/{face}.jpg
  view: {yaw: 110, pitch: -10, roll: 0, fov: 90}
  links: [floor0-15]
- id: floor0-15
  position: [5, 5, 1.6]
  floor: floor0
  faces: ../assets/house/nodes/floor0-15/{face}.jpg
  view: {yaw: 140, pitch: -10, roll: 0, fov: 90}
  links: [floor0-16, floor0-10]
- id: floor0-16
  position: [7, 5, 1.6]
  floor: floor0
  faces: ../assets/house/nodes/floor0-16/{face}.jpg
  view: {yaw: 230, pitch: -10, roll: 0, fov: 90}
- id: floor0-30
  position: [11, 3.5, 1.6]
  floor: floor0
  faces: ../assets/house/nodes/floor0-30/{face}.jpg
  view: {yaw: 250, pitch: -10, roll: 0, fov: 90}
  links: [floor0-11, floor0-12]
- id: floor1-01
  position: [1, 3, 4.3]
  floor: floor1
  faces: ../assets/house/nodes/floor1-01/{face}.jpg
  view: {yaw: 70, pitch: -10, roll: 0, fov: 90}
  links: [floor1-02, floor1-05, floor1-06]
- id: floor1-02
  position: [3, 3, 4.3]
  floor: floor1
  faces: ../assets/house/nodes/floor1-02/{face}.jpg
  view: {yaw: 70, pitch: -10, roll: 0, fov: 90}
  links: [floor1-03, floor1-06, floor1-07]
- id: floor1-03
  position: [5, 3, 4.3]
  floor: floor1
  faces: ../assets/house/nodes/floor1-03/{face}.jpg
  view: {yaw: 70, pitch: -10, roll: 0, fov: 90}
  links: [floor1-04, floor1-07, floor1-08]
- id: floor1-04
  position: [7, 3, 4.3]
  floor: floor1
  faces: ../assets/house/nodes/floor1-04/{face}.jpg
  view: {yaw: 290, pitch: -10, roll: 0, fov: 90}
  links: [floor1-08]
- id: floor1-05
  position: [1, 5, 4.3]
  floor: floor1
  faces: ../assets/house/nodes/floor1-05/{face}.jpg
  view: {yaw: 90, pitch: -10, roll: 0, fov: 90}
  links: [floor1-06, floor1-11, floor1-12, floor1-02]
- id: floor1-06
  position: [3, 5, 4.3]
  floor: floor1
  faces: ../assets/house/nodes/floor1-06/{face}.jpg
  view: {yaw: 90, pitch: -10, roll: 0, fov: 90}
  links: [floor1-07, floor1-12, floor1-13, floor1-03]
- id: floor1-07
  position: [5, 5, 4.3]
  floor: floor1
  faces: ../assets/house/nodes/floor1-07/{face}.jpg
  view: {yaw: 90, pitch: -10, roll: 0, fov: 90}
  links: [floor1-08, floor1-13, floor1-14, floor1-04]
- id: floor1-08
  position: [7, 5, 4.3]
  floor: floor1
  faces: ../assets/house/nodes/floor1-08/{face}.jpg
  view: {yaw: 270, pitch: -10, roll: 0, fov: 90}
  links: [floor1-09, floor1-14, floor1-15]
- id: floor1-09
  position: [9, 5, 4.3]
  floor: floor1
  faces: ../assets/house/nodes/floor1-09/{face}.jpg
  view: {yaw: 270, pitch: -10, roll: 0, fov: 90}
  links: [floor1-10, floor1-15, floor1-16]
- id: floor1-10
  position: [11, 5, 4.3]
  floor: floor1
  faces: ../assets/house/nodes/floor1-10/{face}.jpg
  view: {yaw: 270, pitch: -10, roll: 0, fov: 90}
  links: [floor1-16]
- id: floor1-11
  position: [1, 7, 4.3]
  floor: floor1
  faces: ../assets/house/nodes/floor1-11/{face}.jpg
  view: {yaw: 110, pitch: -10, roll: 0, fov: 90}
  links: [floor1-12, floor1-06]
- id: floor1-12
  position: [3, 7, 4.3]
  floor: floor1
  faces: ../assets/house/nodes/floor1-12/{face}.jpg
  view: {yaw: 110, pitch: -10, roll: 0, fov: 90}
  links: [floor1-13, floor1-07]
- id: floor1-13
  position: [5, 7, 4.3]
  floor: floor1
  faces: ../assets/house/nodes/floor1-13/{face}.jpg
  view: {yaw: 110, pitch: -10, roll: 0, fov: 90}
  links: [floor1-14, floor1-08]
- id: floor1-14
  position: [7, 7, 4.3]
  floor: floor1
  faces: ../assets/house/nodes/floor1-14/{face}.jpg
  view: {yaw: 250, pitch: -10, roll: 0, fov: 90}
  links: [floor1-09]
- id: floor1-15
  position: [9, 7, 4.3]
  floor: floor1
  faces: ../assets/house/nodes/floor1-15/{face}.jpg
  view: {yaw: 250, pitch: -10, roll: 0, fov: 90}
  links: [floor1-16, floor1-10]
- id: floor1-16
  position: [11, 7, 4.3]
  floor: floor1
  faces: ../assets/house/nodes/floor1-16/{face}.jpg
  view: {yaw: 250, pitch: -10, roll: 0, fov: 90}
