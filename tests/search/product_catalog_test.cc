#include "search/product_catalog.h"

#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

namespace contextslam::search {
namespace {

const std::string kSource = CONTEXTSLAM_SOURCE_DIR;

// Writes 'content' to a temporary file named after the running test; returns its path.
std::string WriteCatalog(const std::string& content) {
  const std::string path =
      ::testing::TempDir() + ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".yaml";
  std::ofstream(path) << content;
  return path;
}

CatalogProduct Product(std::vector<std::pair<std::string, double>> categories) {
  CatalogProduct product;
  product.name = "tea";
  product.tag = 0;
  product.categories = std::move(categories);
  return product;
}

Aisle AisleWithTexts(std::vector<std::string> texts) {
  Aisle aisle;
  aisle.texts = std::move(texts);
  return aisle;
}

TEST(LikelyCategories, KeepsThoseAtLeastPhiMinMostLikelyFirst) {
  ProductCatalog catalog;
  catalog.phi_min = 0.3;
  EXPECT_EQ(LikelyCategories(catalog, Product({{"COFFEE", 0.2}, {"TEA", 0.8}})), (std::vector<std::string>{"TEA"}));
  EXPECT_EQ(LikelyCategories(catalog, Product({{"COFFEE", 0.3}, {"SNACKS", 0.1}, {"TEA", 0.6}})),
            (std::vector<std::string>{"TEA", "COFFEE"}));  // 0.3 reaches phi_min
  catalog.phi_min = 0.9;
  EXPECT_TRUE(LikelyCategories(catalog, Product({{"TEA", 0.8}})).empty());
}

TEST(CatalogCategories, NamesEveryCategoryOnceWhateverItsProbability) {
  ProductCatalog catalog;
  catalog.phi_min = 0.5;
  catalog.products = {Product({{"TEA", 0.8}, {"COFFEE", 0.1}}), Product({{"COFFEE", 0.9}, {"SNACKS", 0.05}})};
  EXPECT_EQ(CatalogCategories(catalog), (std::vector<std::string>{"TEA", "COFFEE", "SNACKS"}));
  EXPECT_TRUE(CatalogCategories(ProductCatalog{}).empty());
}

TEST(AisleMayHold, MatchesContextWithinOneEdit) {
  EXPECT_TRUE(AisleMayHold(AisleWithTexts({"CEREA1"}), {"CEREAL"}));          // an OCR substitution
  EXPECT_TRUE(AisleMayHold(AisleWithTexts({"SALE", "cereal"}), {"CEREAL"}));  // case does not matter
  EXPECT_TRUE(AisleMayHold(AisleWithTexts({"CERAL"}), {"CEREAL"}));           // a deletion
  EXPECT_FALSE(AisleMayHold(AisleWithTexts({"CEREA11"}), {"CEREAL"}));        // distance 2
  EXPECT_FALSE(AisleMayHold(AisleWithTexts({"CERE4L5"}), {"CEREAL"}));
  EXPECT_FALSE(AisleMayHold(AisleWithTexts({}), {"CEREAL"}));
  EXPECT_FALSE(AisleMayHold(AisleWithTexts({"CEREAL"}), {}));
  EXPECT_TRUE(AisleMayHold(AisleWithTexts({"TEA", "PASTA"}), {"RICE", "PASTA"}));
}

TEST(LoadProductCatalog, ReadsProductsTagsAndCategories) {
  const std::string path = WriteCatalog(
      "phi_min: 0.3\n"
      "products:\n"
      "  - {name: tea, tag: 0, categories: {TEA: 0.8, COFFEE: 0.2}}\n"
      "  - name: green tea\n"
      "    tag: 1\n"
      "    categories: {TEA: 0.9}\n");
  const auto catalog = LoadProductCatalog(path);
  ASSERT_TRUE(catalog.ok()) << catalog.error().ToString();
  EXPECT_DOUBLE_EQ(catalog.value().phi_min, 0.3);
  ASSERT_EQ(catalog.value().products.size(), 2u);
  const CatalogProduct* tea = catalog.value().Find("tea");
  ASSERT_NE(tea, nullptr);
  EXPECT_EQ(tea->tag, 0);
  ASSERT_EQ(tea->categories.size(), 2u);
  EXPECT_EQ(tea->categories[0], (std::pair<std::string, double>("TEA", 0.8)));
  EXPECT_EQ(catalog.value().Find("green tea")->tag, 1);
  EXPECT_EQ(catalog.value().Find("coffee"), nullptr);
}

// The error names the file and says why; 'line' is the 1-based line it points at (0: any).
void ExpectError(const std::string& content, const std::string& reason_part, std::size_t line = 0) {
  const std::string path = WriteCatalog(content);
  const auto catalog = LoadProductCatalog(path);
  ASSERT_FALSE(catalog.ok());
  EXPECT_EQ(catalog.error().file, path);
  EXPECT_NE(catalog.error().reason.find(reason_part), std::string::npos) << catalog.error().ToString();
  if (line > 0) {
    EXPECT_EQ(catalog.error().line, line) << catalog.error().ToString();
  }
}

TEST(LoadProductCatalog, ErrorsNameTheFileLineAndReason) {
  const auto missing = LoadProductCatalog("/nonexistent/products.yaml");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().file, "/nonexistent/products.yaml");
  EXPECT_NE(missing.error().reason.find("cannot open"), std::string::npos);

  ExpectError("products: [ {name: tea\n", "not valid YAML");
  ExpectError("phi_min: 0.3\nproducts:\n  - {name: tea, tag: 0, categories: {TEA: 1.5}}\n", "[0, 1]", 3);
  ExpectError("phi_min: -0.1\nproducts: []\n", "'phi_min' must lie in [0, 1]", 1);
  ExpectError("products:\n  - {tag: 0, categories: {TEA: 0.8}}\n", "needs a 'name'", 2);
  ExpectError("products:\n  - {name: tea, categories: {TEA: 0.8}}\n", "needs a 'tag'", 2);
  ExpectError("products:\n  - {name: tea, tag: 0}\n", "needs 'categories'", 2);
  ExpectError("products:\n  - {name: tea, tag: 0, categories: {TEA: high}}\n", "must be a number", 2);
  ExpectError("products:\n  - {name: tea, tag: 0, categories: {TEA: 0.8}, aisle: 2}\n", "unknown key 'aisle'", 2);
  ExpectError("phi: 0.3\nproducts: []\n", "unknown key 'phi'", 1);
  ExpectError("phi_min: 0.3\n", "'products' must be a list", 1);
  ExpectError(
      "products:\n  - {name: tea, tag: 0, categories: {TEA: 0.8}}\n  - {name: tea, tag: 1, categories: {TEA: 0.8}}\n",
      "given twice", 3);
  ExpectError(
      "products:\n  - {name: tea, tag: 0, categories: {TEA: 0.8}}\n  - {name: gum, tag: 0, categories: {CANDY: 0.8}}\n",
      "used twice", 3);
}

// The catalogs of the evaluation worlds list every product of the world, with its tag, and
// the category it really is under as its likeliest one.
TEST(LoadProductCatalog, WorldCatalogsCoverEveryWorldProduct) {
  for (const std::string world : {"store-like", "grocery-store"}) {
    const auto catalog = LoadProductCatalog(kSource + "/eval/search/" + world + "-products.yaml");
    ASSERT_TRUE(catalog.ok()) << catalog.error().ToString();
    EXPECT_DOUBLE_EQ(catalog.value().phi_min, 0.3);
    const YAML::Node products = YAML::LoadFile(kSource + "/eval/worlds/" + world + ".yaml")["products"];
    ASSERT_GT(products.size(), 0u);
    EXPECT_EQ(catalog.value().products.size(), products.size()) << world;
    for (const YAML::Node& product : products) {
      const std::string name = product["name"].as<std::string>();
      const CatalogProduct* entry = catalog.value().Find(name);
      ASSERT_NE(entry, nullptr) << world << ": " << name;
      EXPECT_EQ(entry->tag, product["tag"].as<int>()) << name;
      const std::vector<std::string> likely = LikelyCategories(catalog.value(), *entry);
      ASSERT_FALSE(likely.empty()) << name;
      EXPECT_EQ(likely.front(), product["category"].as<std::string>()) << name;
    }
  }
}

}  // namespace
}  // namespace contextslam::search
