# The workflow's settings (studies/Snakefile); override any with --config KEY=VALUE.
shaker: build/shaker          # relative paths are from the repository root
out: studies/out              # every run and analysis (not committed)
docs: docs                    # where the committed figures and tables go
python: /usr/bin/python3
paper_width: 50               # the paper target's width (σ); grains at the paper's 3.33 per σ²
full_width: 200               # the paper_full target's width: the paper's 200σ, N = 133 328
seeds: 10                     # seeds of the reference case per width (window_check, ensembles)
friction_seeds: 3             # seeds per μ of the friction scan
hybrid_seeds: 16              # seeds per configuration of hybrid_map
hybrid_sample_cycles: 80
hybrid_scene: scenes/default.toml
reference_scene: studies/reference/reference_w50.toml
# null: as each scene says (50 transient + 40 sampled cycles, blocks of 1)
transient_cycles: null
sample_cycles: null
block_cycles: null
# null: every case of studies/paper/scenes/ and every plot_*.py; a list: only those (tests)
paper_cases: null
paper_figures: null
