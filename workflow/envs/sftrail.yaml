# The software environment of every rule (`snakemake --sdm conda`): the pins of environment.txt
# (tests/test_workflow.py keeps the two in step) and sftrail itself from this checkout.
channels:
  - conda-forge
  - nodefaults
dependencies:
  - python=3.11
  - pip
  - pip:
      - numpy==2.4.6
      - scipy==1.17.1
      - xarray==2026.9.0
      - netCDF4==1.7.5.1.post1
      - PyYAML==6.0.3
      - jsonschema==4.26.0
      - pandas==3.1.2
      - matplotlib==3.11.2
      - seaborn==0.13.2
      - numba==0.68.1
      - SALib==1.6.0
      - snakemake==9.27.1
      - -e ../..
