"""Speed measurements, each printing JSON: the world step (``lbc speed world``), training throughput
(``lbc speed train``) and the sensors' render time per frame (``lbc speed render``)."""
