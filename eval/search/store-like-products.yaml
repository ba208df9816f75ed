# The product function P(S) (Eq. 1) for eval/worlds/store-like.yaml: the sign categories each
# product may be found under, with probabilities, and the AprilTag beside it on the shelf.
# Each product's true category is the likeliest; a second, plausible one is searched only
# when its probability reaches phi_min.
phi_min: 0.3
products:
  - {name: "tea", tag: 0, categories: {"TEA": 0.8, "COFFEE": 0.2}}
  - {name: "green tea", tag: 1, categories: {"TEA": 0.85}}
  - {name: "coffee", tag: 2, categories: {"COFFEE": 0.8, "TEA": 0.2}}
  - {name: "espresso", tag: 3, categories: {"COFFEE": 0.9}}
  - {name: "cereal", tag: 4, categories: {"CEREAL": 0.85}}
  - {name: "oats", tag: 5, categories: {"CEREAL": 0.7, "BAKING": 0.3}}
  - {name: "juice", tag: 6, categories: {"JUICE": 0.8}}
  - {name: "apple juice", tag: 7, categories: {"JUICE": 0.85}}
  - {name: "chips", tag: 8, categories: {"SNACKS": 0.8, "CANDY": 0.1}}
  - {name: "pretzels", tag: 9, categories: {"SNACKS": 0.85}}
  - {name: "chocolate", tag: 10, categories: {"CANDY": 0.7, "SNACKS": 0.3}}
  - {name: "gum", tag: 11, categories: {"CANDY": 0.8}}
  - {name: "pasta", tag: 12, categories: {"PASTA": 0.9}}
  - {name: "spaghetti", tag: 13, categories: {"PASTA": 0.9}}
  - {name: "rice", tag: 14, categories: {"RICE": 0.85}}
  - {name: "basmati", tag: 15, categories: {"RICE": 0.8, "SPICES": 0.1}}
  - {name: "tomato sauce", tag: 16, categories: {"SAUCE": 0.75, "PASTA": 0.3}}
  - {name: "pesto", tag: 17, categories: {"SAUCE": 0.8, "PASTA": 0.2}}
  - {name: "soup", tag: 18, categories: {"SOUP": 0.85}}
  - {name: "broth", tag: 19, categories: {"SOUP": 0.7, "SAUCE": 0.2}}
  - {name: "beans", tag: 20, categories: {"BEANS": 0.85, "SOUP": 0.1}}
  - {name: "lentils", tag: 21, categories: {"BEANS": 0.7, "RICE": 0.3}}
  - {name: "pepper", tag: 22, categories: {"SPICES": 0.85}}
  - {name: "salt", tag: 23, categories: {"SPICES": 0.8}}
  - {name: "household", tag: 24, categories: {"HOUSEHOLD": 0.8}}
  - {name: "light bulbs", tag: 25, categories: {"HOUSEHOLD": 0.85}}
  - {name: "soap", tag: 26, categories: {"CLEANING": 0.75, "BABY": 0.1}}
  - {name: "bleach", tag: 27, categories: {"CLEANING": 0.8, "LAUNDRY": 0.3}}
  - {name: "paper towels", tag: 28, categories: {"PAPER": 0.85, "CLEANING": 0.1}}
  - {name: "tissues", tag: 29, categories: {"PAPER": 0.8}}
  - {name: "detergent", tag: 30, categories: {"LAUNDRY": 0.8, "CLEANING": 0.3}}
  - {name: "softener", tag: 31, categories: {"LAUNDRY": 0.85}}
  - {name: "cat food", tag: 32, categories: {"PET FOOD": 0.9}}
  - {name: "dog food", tag: 33, categories: {"PET FOOD": 0.9}}
  - {name: "diapers", tag: 34, categories: {"BABY": 0.85, "PAPER": 0.1}}
  - {name: "baby food", tag: 35, categories: {"BABY": 0.8}}
