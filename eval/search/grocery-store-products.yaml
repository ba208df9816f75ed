# The product function P(S) (Eq. 1) for eval/worlds/grocery-store.yaml: the sign categories each
# product may be found under, with probabilities, and the AprilTag beside it on the shelf.
# Each product's true category is the likeliest; a second, plausible one is searched only
# when its probability reaches phi_min.
phi_min: 0.3
products:
  - {name: "milk", tag: 100, categories: {"DAIRY": 0.9}}
  - {name: "yogurt", tag: 101, categories: {"DAIRY": 0.85}}
  - {name: "eggs", tag: 102, categories: {"EGGS": 0.8, "DAIRY": 0.3}}
  - {name: "egg whites", tag: 103, categories: {"EGGS": 0.75, "DAIRY": 0.2}}
  - {name: "cheddar", tag: 104, categories: {"CHEESE": 0.8, "DAIRY": 0.3}}
  - {name: "brie", tag: 105, categories: {"CHEESE": 0.85}}
  - {name: "bread", tag: 106, categories: {"BREAD": 0.85}}
  - {name: "bagels", tag: 107, categories: {"BREAD": 0.7, "CRACKERS": 0.1}}
  - {name: "crackers", tag: 108, categories: {"CRACKERS": 0.8, "BREAD": 0.2}}
  - {name: "rice cakes", tag: 109, categories: {"CRACKERS": 0.7, "CEREAL": 0.2}}
  - {name: "cereal", tag: 110, categories: {"CEREAL": 0.9}}
  - {name: "granola", tag: 111, categories: {"CEREAL": 0.7, "HONEY": 0.3}}
  - {name: "jam", tag: 112, categories: {"JAM": 0.85, "HONEY": 0.1}}
  - {name: "marmalade", tag: 113, categories: {"JAM": 0.8}}
  - {name: "honey", tag: 114, categories: {"HONEY": 0.85, "JAM": 0.1}}
  - {name: "maple syrup", tag: 115, categories: {"HONEY": 0.7, "JAM": 0.2}}
  - {name: "frozen peas", tag: 116, categories: {"FROZEN": 0.9}}
  - {name: "frozen fries", tag: 117, categories: {"FROZEN": 0.85}}
  - {name: "ice cream", tag: 118, categories: {"ICE CREAM": 0.85, "FROZEN": 0.3}}
  - {name: "sorbet", tag: 119, categories: {"ICE CREAM": 0.75, "FROZEN": 0.2}}
  - {name: "pizza", tag: 120, categories: {"PIZZA": 0.8, "FROZEN": 0.3}}
  - {name: "calzone", tag: 121, categories: {"PIZZA": 0.75}}
  - {name: "chicken", tag: 122, categories: {"MEAT": 0.85}}
  - {name: "beef", tag: 123, categories: {"MEAT": 0.9}}
  - {name: "salmon", tag: 124, categories: {"FISH": 0.8, "MEAT": 0.1}}
  - {name: "tuna", tag: 125, categories: {"FISH": 0.85}}
