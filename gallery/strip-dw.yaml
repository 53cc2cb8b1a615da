# A frame strip of one whole FDIT* run on the 2D dividing walls, batch by batch.
figure: strip-dw
title: "Frame strip: one FDIT* run on dw-r2, batch by batch"
caption: >-
  The state after each batch of 200 samples: valid (blue) and invalid (red) samples, the
  forward tree, the best path and the informed set it bounds. Samples that cannot improve the
  current solution are pruned before each new batch.
run:
  scene: ../scenes/dw-r2.yaml
  planner: fdit
  seed: 1
  batches: 6
defaults:
  size: 640x700
  format: [png, svg, pdf]
panels:
  - name: "b{batch}"
    for_each: {batch: [1, 2, 3, 4, 5, 6]}
    caption: "After batch {batch}: {samples} samples ({invalid} invalid), {edges} tree edges, best cost {cost}."
