"""Episode datasets: on-disk format, expert collection, sampling and augmentation."""
