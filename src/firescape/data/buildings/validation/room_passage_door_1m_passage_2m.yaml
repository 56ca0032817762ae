# A 10 m x 10 m room whose 1 m door (an opening in the east wall line) leads into a 2 m wide,
# 5 m long passage with an exit across its far end: the flow through a door with a passage behind it
# (issue 29, step 2), counted out at the passage's end. People start from explicit positions.
firescape_building: 1
name: Room 10 x 10 m, 1 m door into a 2 m passage
cell_size_m: 1.0
floors:
  - name: Room
    population: 40
    map: |
      ##################
      #..........#######
      #..........#######
      #..........#######
      #..........#######
      #................E
      #..........#.....E
      #..........#######
      #..........#######
      #..........#######
      #..........#######
      ##################
