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
  - {name: "bread", tag: 106, categories: {"BREAD": 0.85, "BAKERY": 0.3}}
  - {name: "bagels", tag: 107, categories: {"BREAD": 0.7, "BAKERY": 0.3}}
  - {name: "muffins", tag: 108, categories: {"BAKERY": 0.8, "BREAD": 0.2}}
  - {name: "croissants", tag: 109, categories: {"BAKERY": 0.85}}
  - {name: "jam", tag: 110, categories: {"JAM": 0.85, "HONEY": 0.1}}
  - {name: "marmalade", tag: 111, categories: {"JAM": 0.8}}
  - {name: "honey", tag: 112, categories: {"HONEY": 0.85, "JAM": 0.1}}
  - {name: "maple syrup", tag: 113, categories: {"HONEY": 0.7, "JAM": 0.2}}
  - {name: "frozen peas", tag: 114, categories: {"FROZEN": 0.9}}
  - {name: "frozen fries", tag: 115, categories: {"FROZEN": 0.85}}
  - {name: "ice cream", tag: 116, categories: {"ICE CREAM": 0.85, "FROZEN": 0.3}}
  - {name: "sorbet", tag: 117, categories: {"ICE CREAM": 0.75, "FROZEN": 0.2}}
  - {name: "pizza", tag: 118, categories: {"PIZZA": 0.8, "FROZEN": 0.3}}
  - {name: "calzone", tag: 119, categories: {"PIZZA": 0.75}}
  - {name: "chicken", tag: 120, categories: {"MEAT": 0.85}}
  - {name: "beef", tag: 121, categories: {"MEAT": 0.9}}
  - {name: "salmon", tag: 122, categories: {"FISH": 0.8, "MEAT": 0.1}}
  - {name: "tuna", tag: 123, categories: {"FISH": 0.85}}
