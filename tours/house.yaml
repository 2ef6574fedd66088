name: AC14-FZK-Haus
start: floor0-03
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
opened: [IfcDoor_Haustuer_2jTRqchjf7oB0yhQ6462T0, IfcDoor_Terrassentuer_1M$gxUrX1Fiwe3P64ww7U5, IfcDoor_Innentuer-2_0pGAjlJMP3ifYPATVF5xAR,
  IfcDoor_Innentuer-3_2qiPPF3FrF8OIqfrKiSUqm, IfcDoor_Innentuer-1_1Oms875aH3Wg$9l65H2ZGw]
nodes:
- id: floor0-01
  position: [1, 1, 1.6]
  floor: floor0
  title: Küche 1
  faces: ../assets/house/nodes/floor0-01/{face}.jpg
  depth: ../assets/house/nodes/floor0-01/{face}.depth.exr
  view: {yaw: 70, pitch: -10, roll: 0, fov: 90}
  links: [floor0-02, floor0-07, floor0-08]
- id: floor0-02
  position: [3, 1, 1.6]
  floor: floor0
  title: Küche 2
  faces: ../assets/house/nodes/floor0-02/{face}.jpg
  depth: ../assets/house/nodes/floor0-02/{face}.depth.exr
  view: {yaw: 70, pitch: -10, roll: 0, fov: 90}
  links: [floor0-03, floor0-08, floor0-09]
- id: floor0-03
  position: [5, 1, 1.6]
  floor: floor0
  title: Wohnen 1
  faces: ../assets/house/nodes/floor0-03/{face}.jpg
  depth: ../assets/house/nodes/floor0-03/{face}.depth.exr
  view: {yaw: 140, pitch: -10, roll: 0, fov: 90}
  links: [floor0-04, floor0-09, floor0-10]
- id: floor0-04
  position: [7, 1, 1.6]
  floor: floor0
  title: Wohnen 2
  faces: ../assets/house/nodes/floor0-04/{face}.jpg
  depth: ../assets/house/nodes/floor0-04/{face}.depth.exr
  view: {yaw: 200, pitch: -10, roll: 0, fov: 90}
  links: [floor0-05, floor0-11]
- id: floor0-05
  position: [9, 1, 1.6]
  floor: floor0
  title: Wohnen 3
  faces: ../assets/house/nodes/floor0-05/{face}.jpg
  depth: ../assets/house/nodes/floor0-05/{face}.depth.exr
  view: {yaw: 290, pitch: -10, roll: 0, fov: 90}
  links: [floor0-06, floor0-11]
- id: floor0-06
  position: [11, 1, 1.6]
  floor: floor0
  title: Wohnen 4
  faces: ../assets/house/nodes/floor0-06/{face}.jpg
  depth: ../assets/house/nodes/floor0-06/{face}.depth.exr
  view: {yaw: 290, pitch: -10, roll: 0, fov: 90}
- id: floor0-07
  position: [1, 3, 1.6]
  floor: floor0
  title: Küche 3
  faces: ../assets/house/nodes/floor0-07/{face}.jpg
  depth: ../assets/house/nodes/floor0-07/{face}.depth.exr
  view: {yaw: 100, pitch: -10, roll: 0, fov: 90}
  links: [floor0-08, floor0-02]
- id: floor0-08
  position: [3, 3, 1.6]
  floor: floor0
  title: Küche 4
  faces: ../assets/house/nodes/floor0-08/{face}.jpg
  depth: ../assets/house/nodes/floor0-08/{face}.depth.exr
  view: {yaw: 120, pitch: -10, roll: 0, fov: 90}
  links: [floor0-09, floor0-03]
- id: floor0-09
  position: [5, 3, 1.6]
  floor: floor0
  title: Wohnen 5
  faces: ../assets/house/nodes/floor0-09/{face}.jpg
  depth: ../assets/house/nodes/floor0-09/{face}.depth.exr
  view: {yaw: 160, pitch: -10, roll: 0, fov: 90}
  links: [floor0-10, floor0-15, floor0-16, floor0-04]
- id: floor0-10
  position: [7, 3, 1.6]
  floor: floor0
  title: Wohnen 6
  faces: ../assets/house/nodes/floor0-10/{face}.jpg
  depth: ../assets/house/nodes/floor0-10/{face}.depth.exr
  view: {yaw: 200, pitch: -10, roll: 0, fov: 90}
  links: [floor0-16]
- id: floor0-11
  position: [9, 3, 1.6]
  floor: floor0
  title: Wohnen 7
  faces: ../assets/house/nodes/floor0-11/{face}.jpg
  depth: ../assets/house/nodes/floor0-11/{face}.depth.exr
  view: {yaw: 240, pitch: -10, roll: 0, fov: 90}
  links: [floor0-06, floor1-04]
- id: floor0-12
  position: [11, 3, 1.6]
  floor: floor0
  title: Wohnen 8
  faces: ../assets/house/nodes/floor0-12/{face}.jpg
  depth: ../assets/house/nodes/floor0-12/{face}.depth.exr
  view: {yaw: 260, pitch: -10, roll: 0, fov: 90}
- id: floor0-13
  position: [1, 5, 1.6]
  floor: floor0
  title: Flur 1
  faces: ../assets/house/nodes/floor0-13/{face}.jpg
  depth: ../assets/house/nodes/floor0-13/{face}.depth.exr
  view: {yaw: 270, pitch: -10, roll: 0, fov: 90}
  links: [floor0-14, floor0-20]
- id: floor0-14
  position: [3, 5, 1.6]
  floor: floor0
  title: Flur 2
  faces: ../assets/house/nodes/floor0-14/{face}.jpg
  depth: ../assets/house/nodes/floor0-14/{face}.depth.exr
  view: {yaw: 290, pitch: -10, roll: 0, fov: 90}
  links: [floor0-15]
- id: floor0-15
  position: [5, 5, 1.6]
  floor: floor0
  title: Flur 3
  faces: ../assets/house/nodes/floor0-15/{face}.jpg
  depth: ../assets/house/nodes/floor0-15/{face}.depth.exr
  view: {yaw: 160, pitch: -10, roll: 0, fov: 90}
  links: [floor0-16, floor0-10]
- id: floor0-16
  position: [7, 5, 1.6]
  floor: floor0
  title: Flur 4
  faces: ../assets/house/nodes/floor0-16/{face}.jpg
  depth: ../assets/house/nodes/floor0-16/{face}.depth.exr
  view: {yaw: 200, pitch: -10, roll: 0, fov: 90}
  links: [floor0-17]
- id: floor0-17
  position: [9, 5, 1.6]
  floor: floor0
  title: Schlafzimmer 1
  faces: ../assets/house/nodes/floor0-17/{face}.jpg
  depth: ../assets/house/nodes/floor0-17/{face}.depth.exr
  view: {yaw: 280, pitch: -10, roll: 0, fov: 90}
  links: [floor0-18, floor0-22, floor0-23]
- id: floor0-18
  position: [11, 5, 1.6]
  floor: floor0
  title: Schlafzimmer 2
  faces: ../assets/house/nodes/floor0-18/{face}.jpg
  depth: ../assets/house/nodes/floor0-18/{face}.depth.exr
  view: {yaw: 290, pitch: -10, roll: 0, fov: 90}
  links: [floor0-23]
- id: floor0-19
  position: [1, 7, 1.6]
  floor: floor0
  title: Buero 1
  faces: ../assets/house/nodes/floor0-19/{face}.jpg
  depth: ../assets/house/nodes/floor0-19/{face}.depth.exr
  view: {yaw: 120, pitch: -10, roll: 0, fov: 90}
  links: [floor0-20, floor0-24, floor0-25, floor0-14]
- id: floor0-20
  position: [3, 7, 1.6]
  floor: floor0
  title: Buero 2
  faces: ../assets/house/nodes/floor0-20/{face}.jpg
  depth: ../assets/house/nodes/floor0-20/{face}.depth.exr
  view: {yaw: 310, pitch: -10, roll: 0, fov: 90}
  links: [floor0-25]
- id: floor0-21
  position: [5, 7, 1.6]
  floor: floor0
  title: Bad 1
  faces: ../assets/house/nodes/floor0-21/{face}.jpg
  depth: ../assets/house/nodes/floor0-21/{face}.depth.exr
  view: {yaw: 140, pitch: -10, roll: 0, fov: 90}
  links: [floor0-27]
- id: floor0-22
  position: [9, 7, 1.6]
  floor: floor0
  title: Schlafzimmer 3
  faces: ../assets/house/nodes/floor0-22/{face}.jpg
  depth: ../assets/house/nodes/floor0-22/{face}.depth.exr
  view: {yaw: 200, pitch: -10, roll: 0, fov: 90}
  links: [floor0-23, floor0-28, floor0-29, floor0-18]
- id: floor0-23
  position: [11, 7, 1.6]
  floor: floor0
  title: Schlafzimmer 4
  faces: ../assets/house/nodes/floor0-23/{face}.jpg
  depth: ../assets/house/nodes/floor0-23/{face}.depth.exr
  view: {yaw: 240, pitch: -10, roll: 0, fov: 90}
  links: [floor0-29]
- id: floor0-24
  position: [1, 9, 1.6]
  floor: floor0
  title: Buero 3
  faces: ../assets/house/nodes/floor0-24/{face}.jpg
  depth: ../assets/house/nodes/floor0-24/{face}.depth.exr
  view: {yaw: 140, pitch: -10, roll: 0, fov: 90}
  links: [floor0-25, floor0-20]
- id: floor0-25
  position: [3, 9, 1.6]
  floor: floor0
  title: Buero 4
  faces: ../assets/house/nodes/floor0-25/{face}.jpg
  depth: ../assets/house/nodes/floor0-25/{face}.depth.exr
  view: {yaw: 210, pitch: -10, roll: 0, fov: 90}
- id: floor0-27
  position: [7, 9, 1.6]
  floor: floor0
  title: Bad 2
  faces: ../assets/house/nodes/floor0-27/{face}.jpg
  depth: ../assets/house/nodes/floor0-27/{face}.depth.exr
  view: {yaw: 220, pitch: -10, roll: 0, fov: 90}
- id: floor0-28
  position: [9, 9, 1.6]
  floor: floor0
  title: Schlafzimmer 5
  faces: ../assets/house/nodes/floor0-28/{face}.jpg
  depth: ../assets/house/nodes/floor0-28/{face}.depth.exr
  view: {yaw: 180, pitch: -10, roll: 0, fov: 90}
  links: [floor0-29, floor0-23]
- id: floor0-29
  position: [11, 9, 1.6]
  floor: floor0
  title: Schlafzimmer 6
  faces: ../assets/house/nodes/floor0-29/{face}.jpg
  depth: ../assets/house/nodes/floor0-29/{face}.depth.exr
  view: {yaw: 200, pitch: -10, roll: 0, fov: 90}
- id: floor0-30
  position: [5.5, 5.5, 1.6]
  floor: floor0
  title: Flur 5
  faces: ../assets/house/nodes/floor0-30/{face}.jpg
  depth: ../assets/house/nodes/floor0-30/{face}.depth.exr
  view: {yaw: 190, pitch: -10, roll: 0, fov: 90}
  links: [floor0-15, floor0-21]
- id: floor0-31
  position: [11, 3.5, 1.6]
  floor: floor0
  title: Wohnen 9
  faces: ../assets/house/nodes/floor0-31/{face}.jpg
  depth: ../assets/house/nodes/floor0-31/{face}.depth.exr
  view: {yaw: 250, pitch: -10, roll: 0, fov: 90}
  links: [floor0-11, floor0-12]
- id: floor1-01
  position: [1, 3, 4.3]
  floor: floor1
  title: Galerie 1
  faces: ../assets/house/nodes/floor1-01/{face}.jpg
  depth: ../assets/house/nodes/floor1-01/{face}.depth.exr
  view: {yaw: 70, pitch: -10, roll: 0, fov: 90}
  links: [floor1-02, floor1-05, floor1-06]
- id: floor1-02
  position: [3, 3, 4.3]
  floor: floor1
  title: Galerie 2
  faces: ../assets/house/nodes/floor1-02/{face}.jpg
  depth: ../assets/house/nodes/floor1-02/{face}.depth.exr
  view: {yaw: 70, pitch: -10, roll: 0, fov: 90}
  links: [floor1-03, floor1-06, floor1-07]
- id: floor1-03
  position: [5, 3, 4.3]
  floor: floor1
  title: Galerie 3
  faces: ../assets/house/nodes/floor1-03/{face}.jpg
  depth: ../assets/house/nodes/floor1-03/{face}.depth.exr
  view: {yaw: 70, pitch: -10, roll: 0, fov: 90}
  links: [floor1-04, floor1-07, floor1-08]
- id: floor1-04
  position: [7, 3, 4.3]
  floor: floor1
  title: Galerie 4
  faces: ../assets/house/nodes/floor1-04/{face}.jpg
  depth: ../assets/house/nodes/floor1-04/{face}.depth.exr
  view: {yaw: 290, pitch: -10, roll: 0, fov: 90}
  links: [floor1-08]
- id: floor1-05
  position: [1, 5, 4.3]
  floor: floor1
  title: Galerie 5
  faces: ../assets/house/nodes/floor1-05/{face}.jpg
  depth: ../assets/house/nodes/floor1-05/{face}.depth.exr
  view: {yaw: 90, pitch: -10, roll: 0, fov: 90}
  links: [floor1-06, floor1-11, floor1-12, floor1-02]
- id: floor1-06
  position: [3, 5, 4.3]
  floor: floor1
  title: Galerie 6
  faces: ../assets/house/nodes/floor1-06/{face}.jpg
  depth: ../assets/house/nodes/floor1-06/{face}.depth.exr
  view: {yaw: 90, pitch: -10, roll: 0, fov: 90}
  links: [floor1-07, floor1-12, floor1-13, floor1-03]
- id: floor1-07
  position: [5, 5, 4.3]
  floor: floor1
  title: Galerie 7
  faces: ../assets/house/nodes/floor1-07/{face}.jpg
  depth: ../assets/house/nodes/floor1-07/{face}.depth.exr
  view: {yaw: 90, pitch: -10, roll: 0, fov: 90}
  links: [floor1-08, floor1-13, floor1-14, floor1-04]
- id: floor1-08
  position: [7, 5, 4.3]
  floor: floor1
  title: Galerie 8
  faces: ../assets/house/nodes/floor1-08/{face}.jpg
  depth: ../assets/house/nodes/floor1-08/{face}.depth.exr
  view: {yaw: 270, pitch: -10, roll: 0, fov: 90}
  links: [floor1-09, floor1-14, floor1-15]
- id: floor1-09
  position: [9, 5, 4.3]
  floor: floor1
  title: Galerie 9
  faces: ../assets/house/nodes/floor1-09/{face}.jpg
  depth: ../assets/house/nodes/floor1-09/{face}.depth.exr
  view: {yaw: 270, pitch: -10, roll: 0, fov: 90}
  links: [floor1-10, floor1-15, floor1-16]
- id: floor1-10
  position: [11, 5, 4.3]
  floor: floor1
  title: Galerie 10
  faces: ../assets/house/nodes/floor1-10/{face}.jpg
  depth: ../assets/house/nodes/floor1-10/{face}.depth.exr
  view: {yaw: 270, pitch: -10, roll: 0, fov: 90}
  links: [floor1-16]
- id: floor1-11
  position: [1, 7, 4.3]
  floor: floor1
  title: Galerie 11
  faces: ../assets/house/nodes/floor1-11/{face}.jpg
  depth: ../assets/house/nodes/floor1-11/{face}.depth.exr
  view: {yaw: 110, pitch: -10, roll: 0, fov: 90}
  links: [floor1-12, floor1-06]
- id: floor1-12
  position: [3, 7, 4.3]
  floor: floor1
  title: Galerie 12
  faces: ../assets/house/nodes/floor1-12/{face}.jpg
  depth: ../assets/house/nodes/floor1-12/{face}.depth.exr
  view: {yaw: 110, pitch: -10, roll: 0, fov: 90}
  links: [floor1-13, floor1-07]
- id: floor1-13
  position: [5, 7, 4.3]
  floor: floor1
  title: Galerie 13
  faces: ../assets/house/nodes/floor1-13/{face}.jpg
  depth: ../assets/house/nodes/floor1-13/{face}.depth.exr
  view: {yaw: 110, pitch: -10, roll: 0, fov: 90}
  links: [floor1-14, floor1-08]
- id: floor1-14
  position: [7, 7, 4.3]
  floor: floor1
  title: Galerie 14
  faces: ../assets/house/nodes/floor1-14/{face}.jpg
  depth: ../assets/house/nodes/floor1-14/{face}.depth.exr
  view: {yaw: 250, pitch: -10, roll: 0, fov: 90}
  links: [floor1-09]
- id: floor1-15
  position: [9, 7, 4.3]
  floor: floor1
  title: Galerie 15
  faces: ../assets/house/nodes/floor1-15/{face}.jpg
  depth: ../assets/house/nodes/floor1-15/{face}.depth.exr
  view: {yaw: 250, pitch: -10, roll: 0, fov: 90}
  links: [floor1-16, floor1-10]
- id: floor1-16
  position: [11, 7, 4.3]
  floor: floor1
  title: Galerie 16
  faces: ../assets/house/nodes/floor1-16/{face}.jpg
  depth: ../assets/house/nodes/floor1-16/{face}.depth.exr
  view: {yaw: 250, pitch: -10, roll: 0, fov: 90}
- id: dollhouse
  position: [6, 5]
  floor: floor0
  title: Dollhouse
  links: [floor0-03]
  kind: object
  object:
    frames: ../assets/house/objects/dollhouse/{row}_{column}.jpg
    columns: 36
    rows: 4
    center: [6, 5, 1.1]
    distance: 26
    pan: [0, 10]
    tilt: [70, -15]
    wrap: true
    frame: [0, 1]
    fov: 40
    hotspots:
    - to: floor0-01
      point: [1, 1, 1.6]
      title: Küche
    - to: floor0-11
      point: [9, 3, 1.6]
      title: Wohnen
    - to: floor0-15
      point: [5, 5, 1.6]
      title: Flur
    - to: floor0-19
      point: [1, 7, 1.6]
      title: Buero
    - to: floor0-21
      point: [5, 7, 1.6]
      title: Bad
    - to: floor0-22
      point: [9, 7, 1.6]
      title: Schlafzimmer
