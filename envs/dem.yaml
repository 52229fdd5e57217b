# Conda environment of the DEM rules (snakemake --sdm conda): LAMMPS from its PyPI wheel
# (GRANULAR and OPENMP packages, MPICH), the same wheel as requirements.txt.
channels:
  - conda-forge
dependencies:
  - python=3.11
  - pip
  - pip:
      - numpy==2.4.6
      - scipy==1.17.1
      - pandas==3.1.2
      - PyYAML==6.0.4
      - lammps[mpi]==2025.7.22.4.0
      # this project itself (chute_core, lammps_inputs), from the repository root
      - -e ..
