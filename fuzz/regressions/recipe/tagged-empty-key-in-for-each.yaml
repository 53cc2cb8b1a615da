# Aratf ch.
figure: strip-rr
title: "Frah by batch"
caption: >-
  The sta+te aftesovg, pdf]
panels:
  - name: "b{batch}"
    for_each: {!atch: [1, 2, 3, 4, 5, 6]}
    caption: "Afterbatch {batch}: {samples} s."
