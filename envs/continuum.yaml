# Conda environment of the continuum, comparison and report rules (snakemake --sdm conda).
# Pins equal requirements.txt (tests/pipeline/test_envs.py keeps them in step).
channels:
  - conda-forge
dependencies:
  - python=3.11
  - pip
  - pip:
      - numpy==2.4.6
      - scipy==1.17.1
      - pandas==3.1.2
      - matplotlib==3.11.2
      - PyYAML==6.0.4
      # this project itself (chute_core, chute_workflow, continuum), from the repository root
      - -e ..
