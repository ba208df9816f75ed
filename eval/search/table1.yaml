# The paper's Table 1: the store-like world, every combination of three and of four of tea,
# cereal, pasta and household, two trials each, the second with up to three walkers.
world: ../worlds/store-like.yaml
people_world: ../worlds/store-like-walkers.yaml
catalog: store-like-products.yaml
products: [tea, cereal, pasta, household]
combinations: [3, 4]
trials: 2
people: 3
people_trials: half
strategies: [context, nearest-aisle, explore-all]
max_time: 1800
