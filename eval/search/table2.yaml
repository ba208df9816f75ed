# The paper's Table 2: the grocery store, crackers, cereal, granola and honey, ten trials, the
# second half with two walkers.
world: ../worlds/grocery-store.yaml
catalog: grocery-store-products.yaml
products: [crackers, cereal, granola, honey]
trials: 10
people: 2
people_trials: half
strategies: [context, nearest-aisle, explore-all]
max_time: 1800
