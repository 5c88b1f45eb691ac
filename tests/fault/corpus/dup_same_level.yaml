physics:
  mechanics: none
  mechanics: elastic
