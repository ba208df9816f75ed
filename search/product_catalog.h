#pragma once

#include <string>
#include <vector>

#include "frontend/input_error.h"
#include "search/aisles.h"

namespace contextslam::search {

// The product function P(S) of Eq. 1: for each product, the categories (sign texts) it may be
// found under, with probabilities, and the tag that marks it on the shelf.
struct CatalogProduct {
  std::string name;
  int tag = -1;
  std::vector<std::pair<std::string, double>> categories;  // (category, probability)
};

struct ProductCatalog {
  double phi_min = 0.2;  // categories below this probability are not searched
  std::vector<CatalogProduct> products;
  const CatalogProduct* Find(const std::string& name) const;
};

// Reads a catalog (YAML: phi_min, products: [{name, tag, categories: {TEXT: p, ...}}]).
// Errors name the file, line and reason.
frontend::Result<ProductCatalog> LoadProductCatalog(const std::string& path);

// P(S) (Eq. 1): the categories of 'product' with probability ≥ phi_min, most likely first.
std::vector<std::string> LikelyCategories(const ProductCatalog& catalog, const CatalogProduct& product);

// Every category the catalog names, at any probability.
std::vector<std::string> CatalogCategories(const ProductCatalog& catalog);

// Section 3.6.2: whether 'aisle' may hold a product of one of 'categories': some context text
// of the aisle within Levenshtein distance < 2 of a category.
bool AisleMayHold(const Aisle& aisle, const std::vector<std::string>& categories);
// The same for one text: within Levenshtein distance < 2 of one of 'categories'.
bool TextMayName(const std::string& text, const std::vector<std::string>& categories);

}  // namespace contextslam::search
