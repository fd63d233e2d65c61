#include <cstdio>
int main() {
    std::puts("seeground: under construction");
    return 0;
}
