#include "search/product_catalog.h"

#include <algorithm>
#include <fstream>
#include <set>

#include <yaml-cpp/yaml.h>

#include "frontend/perception/word_dictionary.h"

namespace contextslam::search {
namespace {

// A problem at a node of the file; caught once, in LoadProductCatalog, and turned into an
// InputError naming the file.
struct CatalogError {
  std::size_t line;
  std::string reason;
};

std::size_t LineOf(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? static_cast<std::size_t>(mark.line) + 1 : 0;
}

[[noreturn]] void Fail(const YAML::Node& node, const std::string& reason) { throw CatalogError{LineOf(node), reason}; }

void RejectUnknownKeys(const YAML::Node& map, const std::set<std::string>& allowed, const std::string& where) {
  if (!map.IsMap()) Fail(map, where + " must be a map of keys");
  for (const auto& entry : map) {
    const std::string key = entry.first.as<std::string>();
    if (allowed.count(key) == 0) Fail(entry.first, "unknown key '" + key + "' in " + where);
  }
}

double Probability(const YAML::Node& node, const std::string& what) {
  double p = 0.0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, p)) Fail(node, what + " must be a number");
  if (!(p >= 0.0 && p <= 1.0)) Fail(node, what + " must lie in [0, 1], got " + node.as<std::string>());
  return p;
}

CatalogProduct ReadProduct(const YAML::Node& node, std::size_t index) {
  const std::string where = "products[" + std::to_string(index) + "]";
  RejectUnknownKeys(node, {"name", "tag", "categories"}, where);
  CatalogProduct product;
  const YAML::Node name = node["name"];
  if (!name || !name.IsScalar() || name.as<std::string>().empty()) Fail(node, where + " needs a 'name'");
  product.name = name.as<std::string>();
  const YAML::Node tag = node["tag"];
  if (!tag || !tag.IsScalar() || !YAML::convert<int>::decode(tag, product.tag) || product.tag < 0) {
    Fail(tag ? tag : node, "product '" + product.name + "' needs a 'tag': a tag id, 0 or more");
  }
  const YAML::Node categories = node["categories"];
  if (!categories || !categories.IsMap() || categories.size() == 0) {
    Fail(categories ? categories : node, "product '" + product.name + "' needs 'categories': {TEXT: probability}");
  }
  for (const auto& entry : categories) {
    const std::string text = entry.first.as<std::string>();
    product.categories.emplace_back(
        text, Probability(entry.second, "probability of '" + text + "' for '" + product.name + "'"));
  }
  return product;
}

ProductCatalog ReadCatalog(const YAML::Node& root) {
  RejectUnknownKeys(root, {"phi_min", "products"}, "the catalog");
  ProductCatalog catalog;
  if (root["phi_min"]) catalog.phi_min = Probability(root["phi_min"], "'phi_min'");
  const YAML::Node products = root["products"];
  if (!products || !products.IsSequence()) Fail(products ? products : root, "'products' must be a list");
  std::set<std::string> names;
  std::set<int> tags;
  for (std::size_t i = 0; i < products.size(); ++i) {
    CatalogProduct product = ReadProduct(products[i], i);
    if (!names.insert(product.name).second) Fail(products[i], "product '" + product.name + "' is given twice");
    if (!tags.insert(product.tag).second) {
      Fail(products[i]["tag"], "tag " + std::to_string(product.tag) + " of '" + product.name + "' is used twice");
    }
    catalog.products.push_back(std::move(product));
  }
  return catalog;
}

std::string UpperCase(std::string text) {
  for (char& c : text) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return text;
}

}  // namespace

const CatalogProduct* ProductCatalog::Find(const std::string& name) const {
  for (const CatalogProduct& product : products) {
    if (product.name == name) return &product;
  }
  return nullptr;
}

frontend::Result<ProductCatalog> LoadProductCatalog(const std::string& path) {
  if (!std::ifstream(path)) return frontend::InputError{path, 0, "cannot open the product catalog"};
  try {
    return ReadCatalog(YAML::LoadFile(path));
  } catch (const CatalogError& e) {
    return frontend::InputError{path, e.line, e.reason};
  } catch (const YAML::Exception& e) {
    const std::size_t line = e.mark.line >= 0 ? static_cast<std::size_t>(e.mark.line) + 1 : 0;
    return frontend::InputError{path, line, "not valid YAML: " + e.msg};
  }
}

std::vector<std::string> LikelyCategories(const ProductCatalog& catalog, const CatalogProduct& product) {
  std::vector<std::pair<std::string, double>> likely;
  for (const auto& category : product.categories) {
    if (category.second >= catalog.phi_min) likely.push_back(category);
  }
  std::stable_sort(likely.begin(), likely.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  std::vector<std::string> texts;
  for (const auto& category : likely) texts.push_back(category.first);
  return texts;
}

std::vector<std::string> CatalogCategories(const ProductCatalog& catalog) {
  std::vector<std::string> categories;
  for (const CatalogProduct& product : catalog.products) {
    for (const auto& category : product.categories) {
      if (std::find(categories.begin(), categories.end(), category.first) == categories.end()) {
        categories.push_back(category.first);
      }
    }
  }
  return categories;
}

// Section 3.6.2: Levenshtein distance below 2, ignoring case (OCR and catalogs disagree on it).
bool TextMayName(const std::string& text, const std::vector<std::string>& categories) {
  for (const std::string& category : categories) {
    if (frontend::perception::EditDistance(UpperCase(text), UpperCase(category)) < 2) return true;
  }
  return false;
}

bool AisleMayHold(const Aisle& aisle, const std::vector<std::string>& categories) {
  return std::any_of(aisle.texts.begin(), aisle.texts.end(),
                     [&](const std::string& text) { return TextMayName(text, categories); });
}

}  // namespace contextslam::search
